#include "core/interrupt.hpp"

#include <csignal>

namespace gs {
namespace {
volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_signal(int sig) {
  if (interrupted) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  interrupted = 1;
}
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool interrupt_requested() { return interrupted != 0; }
void request_interrupt() { interrupted = 1; }
void clear_interrupt() { interrupted = 0; }

}  // namespace gs
