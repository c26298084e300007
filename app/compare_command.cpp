#include "app/compare_command.hpp"

#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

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
  const Case isph_case = read_case(cl.case_path, cl.overrides);
  std::vector<Override> wcsph_overrides = cl.overrides;
  wcsph_overrides.push_back({"scheme", "wcsph"});
  const Case wcsph_case = read_case(cl.case_path, wcsph_overrides);
  RunOptions base;
  base.out_dir = cl.out_dir;
  const std::string root = output_directory(isph_case, base) + "/compare";
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  RunOptions isph_options, wcsph_options;
  isph_options.print_config = wcsph_options.print_config = false;
  wcsph_options.warn_unused_ppe_options = false;  // the -ppe_ options are given for the ISPH run
  isph_options.out_dir = root + "/isph";
  wcsph_options.out_dir = root + "/wcsph";
  Case c = isph_case;
  c.scheme = "isph";
  // Both runs are checked before either starts: a refused comparison leaves both directories as they were, and a
  // WCSPH refusal does not come after a finished ISPH run whose earlier results it replaced.
  check_simulation(c, isph_options);
  check_simulation(wcsph_case, wcsph_options);
  if (rank == 0) std::cout << "# compare: ISPH run into " << isph_options.out_dir << std::endl;
  run_simulation(c, isph_options);
  if (rank == 0) std::cout << "# compare: WCSPH run into " << wcsph_options.out_dir << std::endl;
  run_simulation(wcsph_case, wcsph_options);

  if (rank != 0) return exit_ok;
  // Metrics and plots are made by the same script for both runs, so that a user can also compare any two runs.
  const std::string script = std::string(ISPH_TOOLS_DIR) + "/compare.py";
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = std::string(python) + " " + quote(script) + " " + quote(root + "/isph") + " " +
                              quote(root + "/wcsph") + " --out " + quote(root) + " --labels isph wcsph";
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "isph: error: the comparison script failed (" << command << "); the two runs are complete in " << root
              << "/isph and " << root << "/wcsph" << std::endl;
    return exit_run_failed;
  }
  return exit_ok;
}

}  // namespace isph
