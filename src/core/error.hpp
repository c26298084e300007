#pragma once
// Error types. User errors (a bad case file, a bad command line) and run-time failures (a diverged solve, a NaN,
// an unwritable directory) are exceptions carrying a complete message; `main` prints it on one line and maps
// the type to the exit status documented in docs/usage.md.
//
// Programmer errors come in two levels, as MFEM's MFEM_VERIFY and MFEM_ASSERT: ISPH_VERIFY(condition, message)
// is always on, for invariants whose violation would corrupt memory or a PETSc call in a Release build (array
// sizes, index ranges at the PETSc boundary); it throws InternalError with the file, line and message. Plain
// `assert` stays for checks that are too costly, or too local, to keep in Release.
#include <sstream>
#include <stdexcept>
#include <string>

namespace isph {

/// Exit statuses of the `isph` executable (docs/usage.md).
enum ExitStatus : int {
  exit_ok = 0,
  exit_run_failed = 1,   ///< numerical failure: diverged PPE, NaN/Inf, particle left the domain, dt collapse
  exit_bad_input = 2,    ///< malformed case file or command line
  exit_io_failed = 3,    ///< output directory not writable, disk full, unreadable frame
  exit_interrupted = 4,  ///< stopped by SIGINT/SIGTERM after writing a checkpoint
};

/// A problem in the case file or on the command line. The message names the file:line (or --set), the key,
/// the offending value and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure during a run (message names the step, time and particles involved).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failed read or write (message names the path).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The run stopped on SIGINT/SIGTERM after writing a checkpoint (message says how to restart).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A violated internal invariant (ISPH_VERIFY): a bug in isph, not a problem with the input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// A PETSc call returned an error code; PETSc has already printed its own trace.
class PetscFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace isph

/// Call a PETSc function from C++ code and turn a non-zero error code into a PetscFailure.
#define ISPH_PETSC(call)                                                                              \
  do {                                                                                                \
    PetscErrorCode isph_ierr_ = (call);                                                               \
    if (isph_ierr_ != 0)                                                                              \
      throw ::isph::PetscFailure(std::string("PETSc call failed: ") + #call + " (" + __FILE__ + ":" + \
                                 std::to_string(__LINE__) + ")");                                     \
  } while (0)

/// Always-on invariant check: throws InternalError("file:line: invariant 'condition' violated: message"). The
/// message is streamed, so it can carry the offending values: ISPH_VERIFY(p.size() == n, "p has " << p.size()).
#define ISPH_VERIFY(condition, message)                                                                        \
  do {                                                                                                         \
    if (!(condition)) {                                                                                        \
      std::ostringstream isph_verify_msg_;                                                                     \
      isph_verify_msg_ << __FILE__ << ":" << __LINE__ << ": invariant '" #condition "' violated: " << message; \
      throw ::isph::InternalError(isph_verify_msg_.str());                                                     \
    }                                                                                                          \
  } while (0)
