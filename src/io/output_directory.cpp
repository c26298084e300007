#include "io/output_directory.hpp"

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace isph {

namespace fs = std::filesystem;

void prepare_output_directory(const std::string& dir, bool fresh, const Communicator& comm) {
  std::string error;
  if (comm.is_root()) {
    try {
      fs::create_directories(dir + "/frames");
      const std::string probe = dir + "/.isph_write_test";
      std::ofstream test(probe);
      if (!(test << "ok") || !test.flush()) throw IoError("");
      test.close();
      fs::remove(probe);
      if (fresh) {
        for (const char* name : {"summary.json", "particles.xmf", "probes.csv", "gauges.csv", "forces.csv", "log.csv"})
          fs::remove(dir + "/" + name);
        for (const auto& entry : fs::directory_iterator(dir + "/frames")) {
          const std::string name = entry.path().filename().string();
          const bool ours =
              (name.rfind("frame_", 0) == 0 || name.rfind("failed_", 0) == 0 || name.rfind("checkpoint_", 0) == 0) &&
              (entry.path().extension() == ".h5" || entry.path().extension() == ".tmp");
          if (ours) fs::remove(entry.path());
        }
      }
    } catch (const std::exception&) {
      error = dir +
              ": the output directory cannot be created or written (check the path and permissions, or "
              "choose another with --out)";
    }
  }
  if (comm.any(!error.empty())) throw IoError(error.empty() ? dir + ": output directory not writable" : error);
}

}  // namespace isph
