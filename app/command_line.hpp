#pragma once
// The `isph` command line:
//
//   isph run CASE [--out DIR] [--set key.path=value]... [PETSc options]
//   isph compare CASE [--schemes isph,wcsph,riemann] [--out DIR] [--set key.path=value]... [PETSc options]
//   isph --help | --version
//
// Our own options have two dashes; every single-dash argument (and the value after it) is passed to PETSc
// untouched, so that -ppe_ksp_type, -ppe_pc_hypre_boomeramg_*, -log_view and the rest work as in any PETSc code.
#include <string>
#include <vector>

#include "case/case.hpp"

namespace isph {

struct CommandLine {
  std::string command;  ///< run, compare, help, version
  std::string case_path;
  std::string out_dir;
  std::string restart;  ///< --restart DIR|FRAME.h5
  std::vector<Override> overrides;
  std::vector<std::string> petsc_args;  ///< without argv[0]
  /// compare: the schemes to run, in this order (--schemes, default all three).
  std::vector<std::string> schemes{"isph", "wcsph", "riemann"};
};

/// Parse argv. Throws InputError with a one-line reason on a malformed command line.
CommandLine parse_command_line(int argc, const char* const* argv);

/// The text `isph --help` prints.
std::string usage_text();

}  // namespace isph
