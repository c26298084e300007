#pragma once
// The output directory of a run (docs/output.md): created and proved writable before the run starts.
#include <string>

#include "core/communicator.hpp"

namespace isph {

/// Create `dir` and `dir`/frames and prove they are writable. A fresh run (`fresh`) clears the outputs an earlier
/// run left there (they would otherwise mix with this run's); a restart keeps them. Throws IoError naming the
/// directory. Call it only once everything that can be refused (case, command line, solver options) has been
/// checked: a refused run must leave the directory as it was.
void prepare_output_directory(const std::string& dir, bool fresh, const Communicator& comm);

}  // namespace isph
