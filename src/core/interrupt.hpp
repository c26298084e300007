#pragma once
// SIGINT and SIGTERM: the first asks the run to stop after the current step (it writes a checkpoint frame and
// exits with status 4, docs/usage.md); a second one exits at once. Frames are written under a temporary name and
// renamed when complete, so exiting at any moment leaves every finished frame intact.
//
// The flag is the one piece of process-wide state in isph: a signal handler can reach nothing else.
namespace isph {

/// Install the handlers (replacing PETSc's, which would abort the run with a stack trace).
void install_interrupt_handlers();

/// True once SIGINT or SIGTERM has arrived.
bool interrupt_requested();

}  // namespace isph
