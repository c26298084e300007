#pragma once
// The driver of a run: builds the particles from the case, owns the scheme and the outputs, and runs the time
// loop
//
//     update_neighbours -> [frame, probes] -> dt = time_step() -> scheme.step(dt) -> check_state -> log
//
// writing everything docs/output.md describes under the output directory. (ISPH rebuilds the neighbours inside its
// step, at the midpoint; the driver then updates them only before an output.)
#include <string>

#include "case/case.hpp"

namespace isph {

struct RunOptions {
  std::string out_dir;  ///< output directory; empty: out/<case name>
  std::string restart;  ///< restart from this frame file, or from the newest complete frame in this directory
  bool print_config = true;
  bool progress = true;
  bool check_only = false;
  bool warn_unused_ppe_options = true;  ///< say that -ppe_ options do nothing for WCSPH (isph compare: they are ISPH's)
                                        ///< ///< build and check everything, touch no file (check_simulation)
};

/// Everything run_simulation() refuses before it touches the output directory (the case's particles and memory,
/// the scheme and its PETSc options, a restart frame), without touching it: `isph compare` checks both of its runs
/// this way before the first one starts. Throws as run_simulation() does.
void check_simulation(const Case& c, RunOptions options);

/// Run a case to its end time. Throws InputError, RunError or IoError (see core/error.hpp).
void run_simulation(const Case& c, const RunOptions& options);

/// The output directory a run of `c` uses with `options`.
std::string output_directory(const Case& c, const RunOptions& options);

}  // namespace isph
