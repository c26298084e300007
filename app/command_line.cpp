#include "app/command_line.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>

#include "core/error.hpp"

namespace isph {

std::string usage_text() {
  return R"(isph: incompressible SPH for free-surface water waves (PETSc + hypre)

Usage:
  isph run CASE [--out DIR] [--restart DIR|FRAME.h5] [--set key.path=value]... [PETSc options]
  isph compare CASE [--schemes isph,wcsph,riemann] [--out DIR] [--set key.path=value]... [PETSc options]
  isph --help
  isph --version

Commands:
  run CASE            run the case file CASE (YAML, see docs/case-files.md) to its end time
  compare CASE        run CASE with the ISPH, WCSPH and Riemann-SPH schemes and compare their pressure:
                      metrics.json, a table and plots in out/<name>/compare/ (docs/compare.md)

Options:
  --out DIR           write the output to DIR (frames in DIR/frames) instead of out/<case name>
  --schemes LIST      compare: the schemes to run, comma-separated (default isph,wcsph,riemann)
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

namespace {

/// Our arguments and PETSc's, in their original order. PETSc options have one dash; the token right after one
/// that does not start with a dash is its value (-ppe_ksp_type cg), and so is a negative number (-ppe_ksp_rtol
/// -1, which starts with a dash anyway). Everything else is ours.
void split_petsc_arguments(int argc, const char* const* argv, std::vector<std::string>& ours,
                           std::vector<std::string>& petsc) {
  bool after_petsc_option = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    const bool single_dash = a.size() > 1 && a[0] == '-' && a[1] != '-';
    if (single_dash || (after_petsc_option && !a.empty() && a[0] != '-')) {
      petsc.push_back(a);
      after_petsc_option = single_dash;
    } else {
      ours.push_back(a);
      after_petsc_option = false;
    }
  }
}

/// The one-line reason for an argument CLI11 left over: an unknown option or a second case file.
[[noreturn]] void refuse_extra(const std::string& command, const std::string& extra) {
  if (extra.rfind("--", 0) == 0)
    throw InputError("unknown option '" + extra +
                     "' (our options have two dashes: --out, --set; PETSc options have one, e.g. -ppe_ksp_type)");
  throw InputError("unexpected argument '" + extra + "': isph " + command + " takes one case file (try: isph --help)");
}

/// The --schemes list of `isph compare`: known schemes, each once.
std::vector<std::string> parse_schemes(const std::string& list) {
  std::vector<std::string> schemes;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (name != "isph" && name != "wcsph" && name != "riemann")
      throw InputError("--schemes: unknown scheme '" + name + "' (isph, wcsph, riemann, comma-separated)");
    if (std::find(schemes.begin(), schemes.end(), name) != schemes.end())
      throw InputError("--schemes: scheme '" + name + "' given twice");
    schemes.push_back(name);
    start = comma + 1;
  }
  return schemes;
}

}  // namespace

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

  std::vector<std::string> ours;
  split_petsc_arguments(argc, argv, ours, cl.petsc_args);

  // CLI11 parses our part; every message stays ours (docs/usage.md), so CLI11's own help is off and what it does
  // not recognise is left over for refuse_extra().
  CLI::App app("isph " + first);
  app.set_help_flag();
  app.allow_extras();
  bool help = false;
  std::vector<std::string> sets;
  std::string schemes;
  app.add_flag("--help", help);
  app.add_option("--out", cl.out_dir);
  app.add_option("--restart", cl.restart);
  app.add_option("--set", sets)->allow_extra_args(false);
  app.add_option("--schemes", schemes);
  app.add_option("case", cl.case_path);
  std::vector<std::string> reversed(ours.rbegin(), ours.rend());  // CLI11 takes the arguments last-first
  try {
    app.parse(reversed);
  } catch (const CLI::ArgumentMismatch& e) {
    for (const char* option : {"--out", "--restart", "--set", "--schemes"})
      if (std::string(e.what()).find(option) != std::string::npos)
        throw InputError(std::string(option) + " needs a value (try: isph --help)");
    throw InputError(std::string(e.what()) + " (try: isph --help)");
  } catch (const CLI::ParseError& e) {
    throw InputError(std::string(e.what()) + " (try: isph --help)");
  }
  if (help) {
    cl.command = "help";
    return cl;
  }
  for (const auto& extra : app.remaining()) refuse_extra(cl.command, extra);
  if (app.count("--out") && cl.out_dir.empty()) throw InputError("--out needs a directory");
  if (app.count("--schemes")) {
    if (cl.command != "compare") throw InputError("--schemes is an option of isph compare, not of isph " + cl.command);
    cl.schemes = parse_schemes(schemes);
  }
  if (app.count("--restart") && cl.restart.empty())
    throw InputError("--restart needs an output directory or a frame file");
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set needs key.path=value, got '" + kv + "'");
    cl.overrides.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
  }
  if (cl.case_path.empty())
    throw InputError("isph " + cl.command + " needs a case file: isph " + cl.command + " CASE (try: isph --help)");
  return cl;
}

}  // namespace isph
