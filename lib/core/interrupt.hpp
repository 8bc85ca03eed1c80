// Cooperative interruption: SIGINT and SIGTERM set a flag that long loops poll between steps,
// so a pre-empted run writes a checkpoint and exits with Exit::interrupted instead of dying
// mid-write. A second signal while the first is being handled restores the default action.
#pragma once

namespace gs {

void install_interrupt_handlers();
bool interrupt_requested();
void request_interrupt();  // for tests: behave as if a signal arrived
void clear_interrupt();

}  // namespace gs
