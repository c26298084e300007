#include "core/interrupt.hpp"

#include <signal.h>
#include <unistd.h>

#include "core/error.hpp"

namespace isph {

namespace {

volatile sig_atomic_t interrupted = 0;

extern "C" void on_interrupt(int) {
  if (interrupted) _exit(exit_interrupted);  // second signal: leave now (async-signal-safe)
  interrupted = 1;
  static const char message[] =
      "\nisph: interrupt received: finishing the step and writing a checkpoint "
      "(send it again to quit at once)\n";
  (void)!write(STDERR_FILENO, message, sizeof message - 1);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupt_requested() { return interrupted != 0; }

}  // namespace isph
