// isph: the command-line front end. Parses our options, hands the single-dash ones to PETSc, reads the case and
// runs it. Every failure ends here as one line on stderr and the exit status of core/error.hpp.
#include <petscsys.h>

#include <cstring>
#include <iostream>
#include <vector>

#include "app/command_line.hpp"
#include "app/compare_command.hpp"
#include "case/case.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "isph/version.hpp"
#include "solvers/simulation.hpp"

namespace {

const char help[] =
    "isph: incompressible SPH for free-surface water waves.\n"
    "Usage: isph run CASE [--out DIR] [--set key=value]... [PETSc options]; the PPE solver has prefix ppe_.\n";

int report(int rank, const char* kind, const std::exception& e, int status) {
  if (rank == 0) std::cerr << "isph: " << kind << ": " << e.what() << std::endl;
  return status;
}

/// Warn about -ppe_ options nobody read: most likely a typo the user would want to know about.
void warn_unused_solver_options() {
  PetscInt n = 0;
  char** names = nullptr;
  char** values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &n, &names, &values)) return;
  for (PetscInt k = 0; k < n; ++k)
    if (std::strncmp(names[k], "ppe_", 4) == 0)
      PetscPrintf(PETSC_COMM_WORLD, "isph: warning: PETSc option -%s was never used (misspelt?)\n", names[k]);
  PetscOptionsLeftRestore(nullptr, &n, &names, &values);
}

}  // namespace

int main(int argc, char** argv) {
  isph::CommandLine cl;
  try {
    cl = isph::parse_command_line(argc, argv);
  } catch (const isph::InputError& e) {
    std::cerr << "isph: error: " << e.what() << std::endl;
    return isph::exit_bad_input;
  }
  if (cl.command == "help") {
    std::cout << isph::usage_text();
    return isph::exit_ok;
  }
  if (cl.command == "version") {
    std::cout << "isph " << isph::version_string << "\n";
    return isph::exit_ok;
  }

  // PETSc sees argv[0] and the single-dash options only.
  std::vector<char*> petsc_argv{argv[0]};
  for (auto& a : cl.petsc_args) petsc_argv.push_back(a.data());
  petsc_argv.push_back(nullptr);
  int petsc_argc = static_cast<int>(petsc_argv.size()) - 1;
  char** petsc_argv_ptr = petsc_argv.data();
  if (PetscInitialize(&petsc_argc, &petsc_argv_ptr, nullptr, help) != 0) {
    std::cerr << "isph: error: PETSc failed to initialise" << std::endl;
    return isph::exit_run_failed;
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  if (size > 1) {
    // The particles are not distributed among processes yet: every rank would run the whole case, solve its own
    // copy of the PPE and write duplicated rows. Refuse rather than produce that (docs/usage.md).
    if (rank == 0)
      std::cerr << "isph: error: isph runs on one process; mpirun started " << size
                << " (domain decomposition is not available yet: run without mpirun, or with -np 1)" << std::endl;
    PetscFinalize();
    return isph::exit_bad_input;
  }
  // Our handlers instead of PETSc's: SIGINT/SIGTERM end the run cleanly with a checkpoint.
  PetscPopSignalHandler();
  isph::install_interrupt_handlers();

  int status = isph::exit_ok;
  try {
    if (cl.command == "compare") {
      status = isph::run_compare(cl);
    } else {
      const isph::Case c = isph::read_case(cl.case_path, cl.overrides);
      isph::RunOptions options;
      options.out_dir = cl.out_dir;
      options.restart = cl.restart;
      isph::run_simulation(c, options);
    }
    warn_unused_solver_options();
  } catch (const isph::InputError& e) {
    status = report(rank, "error", e, isph::exit_bad_input);
  } catch (const isph::IoError& e) {
    status = report(rank, "error", e, isph::exit_io_failed);
  } catch (const isph::RunError& e) {
    status = report(rank, "run failed", e, isph::exit_run_failed);
  } catch (const isph::Interrupted& e) {
    status = report(rank, "stopped", e, isph::exit_interrupted);
  } catch (const isph::PetscFailure& e) {
    status = report(rank, "PETSc error", e, isph::exit_run_failed);
  } catch (const std::exception& e) {
    status = report(rank, "error", e, isph::exit_run_failed);
  }
  PetscFinalize();
  return status;
}
