#include "app/compare_command.hpp"

#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "core/error.hpp"
#include "solvers/simulation.hpp"

#ifndef ISPH_TOOLS_DIR
#define ISPH_TOOLS_DIR "tools"
#endif

namespace isph {

namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

int run_compare(const CommandLine& cl) {
  // Every case is read (and so checked) before the first run starts.
  std::vector<Case> cases;
  for (const auto& scheme : cl.schemes) {
    std::vector<Override> overrides = cl.overrides;
    overrides.push_back({"scheme", scheme});
    cases.push_back(read_case(cl.case_path, overrides));
  }
  RunOptions base;
  base.out_dir = cl.out_dir;
  const std::string root = output_directory(cases.front(), base) + "/compare";
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  std::vector<RunOptions> options(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    options[k].print_config = false;
    options[k].out_dir = root + "/" + cl.schemes[k];
    // The -ppe_ options are given for the ISPH run; the weakly compressible runs check them without a warning.
    options[k].warn_unused_ppe_options = cl.schemes[k] == "isph";
  }
  // Every run is checked before any starts: a refused comparison leaves every directory as it was, and a refusal does
  // not come after a finished run whose earlier results it replaced.
  for (std::size_t k = 0; k < cases.size(); ++k) check_simulation(cases[k], options[k]);
  std::string runs, labels;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (rank == 0) std::cout << "# compare: " << cl.schemes[k] << " run into " << options[k].out_dir << std::endl;
    run_simulation(cases[k], options[k]);
    runs += " " + quote(options[k].out_dir);
    labels += " " + cl.schemes[k];
  }

  if (rank != 0) return exit_ok;
  // Metrics and plots are made by the same script for every run, so that a user can also compare any runs.
  const std::string script = std::string(ISPH_TOOLS_DIR) + "/compare.py";
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command =
      std::string(python) + " " + quote(script) + runs + " --out " + quote(root) + " --labels" + labels;
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "isph: error: the comparison script failed (" << command << "); the runs are complete in " << root
              << "/<scheme>" << std::endl;
    return exit_run_failed;
  }
  return exit_ok;
}

}  // namespace isph
