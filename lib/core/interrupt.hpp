// Cooperative interruption: SIGINT and SIGTERM set a flag that long loops poll between steps,
// so a pre-empted run writes a checkpoint and exits with Exit::interrupted instead of dying
// mid-write. A second signal while the first is being handled restores the default action.
#pragma once

namespace gs {

void install_interrupt_handlers();
bool interrupt_requested();
int interrupt_signal();    // the signal that arrived (SIGINT when request_interrupt() was used)
void request_interrupt();  // for tests: behave as if a signal arrived
void clear_interrupt();

// Throws Interrupted ("<where>: interrupted by SIGINT") when a signal has arrived: the poll
// of a tool that keeps no checkpoint (the tool frame turns it into exit 128 + signal and
// removes what the run had written).
void throw_if_interrupted(const char* where);

}  // namespace gs
