#include "core/interrupt.hpp"

#include <csignal>
#include <string>

#include "core/error.hpp"

namespace gs {
namespace {
volatile std::sig_atomic_t interrupted = 0;  // 0 or the signal number

extern "C" void on_signal(int sig) {
  if (interrupted) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  interrupted = sig;
}
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool interrupt_requested() { return interrupted != 0; }
int interrupt_signal() { return interrupted; }
void request_interrupt() { interrupted = SIGINT; }
void clear_interrupt() { interrupted = 0; }

void throw_if_interrupted(const char* where) {
  if (!interrupted) return;
  throw Interrupted(std::string(where) + ": interrupted by " + (interrupted == SIGTERM ? "SIGTERM" : "SIGINT"));
}

}  // namespace gs
