#include "app/command_line.hpp"

#include "core/error.hpp"

namespace isph {

std::string usage_text() {
  return R"(isph: incompressible SPH for free-surface water waves (PETSc + hypre)

Usage:
  isph run CASE [--out DIR] [--restart DIR|FRAME.h5] [--set key.path=value]... [PETSc options]
  isph compare CASE [--out DIR] [--set key.path=value]... [PETSc options]
  isph --help
  isph --version

Commands:
  run CASE            run the case file CASE (YAML, see docs/case-files.md) to its end time
  compare CASE        run CASE with the ISPH and the WCSPH scheme and compare their pressure: metrics.json,
                      a table and plots in out/<name>/compare/ (docs/compare.md)

Options:
  --out DIR           write the output to DIR (frames in DIR/frames) instead of out/<case name>
  --restart DIR|FILE  continue a run from the newest complete frame or checkpoint in DIR/frames, or from a frame
                      file; the case file must be the same (docs/usage.md)
  --set key=value     override a case-file value, e.g. --set time.end=0.5 --set particle_spacing=0.01;
                      dotted paths reach nested keys, numbers index lists (geometry.1.max=[1,1])
  --help              print this text
  --version           print the version

PETSc options (single dash) tune the pressure Poisson solver, prefix ppe_:
  -ppe_ksp_type cg|gmres|bcgs...   -ppe_ksp_rtol 1e-8   -ppe_ksp_monitor
  -ppe_pc_type hypre|gamg|...      -ppe_pc_hypre_boomeramg_strong_threshold 0.5 (and other BoomerAMG options)
  -log_view                        time of every stage of the step (events isph*)

Exit status: 0 success, 1 run failed (diverged solve, NaN, particle left the domain), 2 bad case file or
command line, 3 output not writable or frame unreadable, 4 interrupted (checkpoint written). See docs/usage.md.
)";
}

CommandLine parse_command_line(int argc, const char* const* argv) {
  CommandLine cl;
  if (argc < 2) throw InputError("no command given (try: isph --help)");
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    cl.command = "help";
    return cl;
  }
  if (first == "--version") {
    cl.command = "version";
    return cl;
  }
  if (first != "run" && first != "compare") throw InputError("unknown command '" + first + "' (try: isph --help)");
  cl.command = first;
  bool in_petsc_option = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value_of = [&](const std::string& option) -> std::string {
      const auto eq = a.find('=');
      if (a.rfind(option + "=", 0) == 0) return a.substr(eq + 1);
      if (k + 1 >= argc) throw InputError(option + " needs a value (try: isph --help)");
      return argv[++k];
    };
    if (a == "--out" || a.rfind("--out=", 0) == 0) {
      cl.out_dir = value_of("--out");
      if (cl.out_dir.empty()) throw InputError("--out needs a directory");
      in_petsc_option = false;
    } else if (a == "--restart" || a.rfind("--restart=", 0) == 0) {
      cl.restart = value_of("--restart");
      if (cl.restart.empty()) throw InputError("--restart needs an output directory or a frame file");
      in_petsc_option = false;
    } else if (a == "--set" || a.rfind("--set=", 0) == 0) {
      const std::string kv = value_of("--set");
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw InputError("--set needs key.path=value, got '" + kv + "'");
      cl.overrides.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
      in_petsc_option = false;
    } else if (a == "--help") {
      cl.command = "help";
      return cl;
    } else if (a.rfind("--", 0) == 0) {
      throw InputError("unknown option '" + a +
                       "' (our options have two dashes: --out, --set; PETSc options "
                       "have one, e.g. -ppe_ksp_type)");
    } else if (!a.empty() && a[0] == '-') {
      cl.petsc_args.push_back(a);
      in_petsc_option = true;
    } else if (cl.case_path.empty() && !in_petsc_option) {
      cl.case_path = a;
    } else {
      // The value of the preceding PETSc option.
      cl.petsc_args.push_back(a);
      in_petsc_option = false;
    }
  }
  if (cl.case_path.empty())
    throw InputError("isph " + cl.command + " needs a case file: isph " + cl.command + " CASE (try: isph --help)");
  return cl;
}

}  // namespace isph
