"""The validation runs: which case, at which settings, into which directory; run them on a pool of processes."""
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

from . import channel

# Runs are listed longest first so that a pool of two finishes them in about the time of the longest chain.
CHANNEL_RESOLUTIONS = (10, 20, 40, 80)   # particles between the plates; 40 is the case files' default
DEFAULT_RESOLUTION = 40
CONVERGED_PPE = ["--set", "pressure_solver.atol=1e-50",
                 "-ppe_pc_hypre_boomeramg_relax_type_coarse", "symmetric-SOR/Jacobi"]


class Run:
    def __init__(self, name, case, args=(), note=""):
        self.name = name            # output subdirectory and key
        self.case = case            # path relative to the repository root
        self.args = list(args)      # extra isph arguments (--set ..., PETSc options)
        self.note = note
        self.seconds = None         # wall time measured here
        self.returncode = None
        self.error = ""

    def command(self, isph, out):
        return [isph, "run", self.case, "--out", os.path.join(out, self.name), *self.args]

    def shell_command(self, out):
        """The command a user types from the repository root to repeat this run."""
        def quote(a):
            return f"'{a}'" if any(c in a for c in " []{},") else a
        return " ".join(quote(a) for a in ["build/isph", "run", self.case, "--out", f"{out}/{self.name}",
                                            *self.args])


# Round-off members: a run repeated with its PPE tolerance 1.5% and 3% looser, pressure_solver.rtol = RTOL0 (1 +
# RTOL_STEP k). Every solve is as accurate as the default's, but some stop one Krylov iteration earlier or later,
# and the flow carries that difference on: where the particles' disorder is chaotic (shifting in waves, impacts) a
# measure scatters from member to member, and the spread says how far one run can be trusted (docs/theory.md, "Run-
# to-run scatter"). Member 0 is the run itself.
RTOL0 = 1e-8       # pressure_solver.rtol of the case files (the default)
RTOL_STEP = 0.015  # relative step of rtol between members
ROUNDOFF_MEMBERS = 2   # besides the run itself, for the runs whose measures scatter (below)


def rtol_args(k):
    """The isph arguments of round-off member k (k = 0: the default tolerance)."""
    return ["--set", f"pressure_solver.rtol={RTOL0 * (1.0 + RTOL_STEP * k):.6g}"]


def member_names(name, n=ROUNDOFF_MEMBERS):
    """The names of members 1..n of run `name`: <name>_r<k>."""
    return [f"{name}_r{k}" for k in range(1, n + 1)]


def roundoff_members(run, n=ROUNDOFF_MEMBERS):
    """Members 1..n of `run`."""
    return [Run(member, run.case, run.args + rtol_args(k), note=f"{run.note}; round-off member {k}")
            for k, member in enumerate(member_names(run.name, n), start=1)]


def member_directories(out, name, n=ROUNDOFF_MEMBERS):
    """The output directories of run `name` and of its round-off members that finished (summary.json): outputs of
    an older tools/validate without members give the run alone."""
    return [os.path.join(out, m) for m in [name] + member_names(name, n)
            if os.path.exists(os.path.join(out, m, "summary.json"))]


def mean_and_values(values, fmt):
    """A measure over a run and its round-off members as text: "mean (a, b, c)", or the value of a run alone."""
    text = fmt(float(sum(values) / len(values)))
    return text if len(values) == 1 else f"{text} ({', '.join(fmt(v) for v in values)})"


def base_name(name):
    """The run a round-off member belongs to (the name itself for a run)."""
    return re.sub(r"_r[0-9]+$", "", name)


# The water-wave cases (tools/validation/waves.py), each run as its case file is.
WAVE_RUNS = ("wavemaker", "progressive_wave", "solitary_slope", "sloshing", "sloshing_violent", "bore")
GROUPS = ("channel", "standing_wave", "hydrostatic", "waves", "impact")

# The dam-break first impact (tools/validation/targets.py): the case to t = 0.6 s (the front reaches the wall at
# about 0.3 s), at its own spacing, at half the spacing and at half the time step (both time-step numbers halved,
# so whichever limits dt halves it); and the free fall beside a wall (the ctest fall_beside_wall's case).
IMPACT_END = ["--set", "time.end=0.6", "--set", "output.probe_interval=0"]
IMPACT_RUNS = [("dam_break_impact_fine", "cases/dam_break.yaml", IMPACT_END + ["--set", "particle_spacing=0.0025"],
                "dx = 2.5 mm, to t = 0.6 s"),
               ("dam_break_impact_dt_half", "cases/dam_break.yaml",
                IMPACT_END + ["--set", "time.cfl=0.125", "--set", "time.force_number=0.0625"],
                "dt / 2, to t = 0.6 s"),
               ("dam_break_impact", "cases/dam_break.yaml", IMPACT_END, "the case to t = 0.6 s"),
               ("fall_beside_wall", "tests/integration/fall_beside_wall.yaml", [], "the ctest's case")]


# The shifting study (tools/validation/shifting.py): the same flow with shifting off and on, set explicitly so
# that the comparison does not depend on the default.
SHIFTING_STANDING = ["--set", "particle_spacing=0.02", "--set", "time.end=3.5"]   # the ctest standing_wave_coarse
SHIFTING_HYDROSTATIC = ["--set", "time.end=10", "--set", "time.output_interval=1",   # the ctest hydrostatic_10s_narrow
                        "--set", "geometry.0.max=[0.2, 0.7]", "--set", "geometry.1.max=[0.2, 0.5]",
                        "--set", "probes=[{name: bottom, position: [0.1, 0.0]}]"]
# The bore and the violent sloshing with shifting on are the case runs themselves (shifting is on by default;
# tools/validation/waves_report.py checks their config.yaml says so).
SHIFTING_RUNS = [(f"shifting_{flow}_{state}", case, args + ["--set", f"shifting.enabled={str(state == 'on').lower()}"])
                 for flow, case, args, states in (("bore", "cases/bore.yaml", [], ("off",)),
                                                  ("violent", "cases/sloshing_violent.yaml", [], ("off",)),
                                                  ("standing", "cases/standing_wave.yaml", SHIFTING_STANDING,
                                                   ("off", "on")),
                                                  ("hydrostatic", "cases/hydrostatic.yaml", SHIFTING_HYDROSTATIC,
                                                   ("off", "on")))
                 for state in states]
# The wavemaker at a finer spacing, dx = 1/80 m (4 particles per wave height), to show how the wave height at the
# gauges depends on resolution.
WAVEMAKER_FINE = ["--set", "particle_spacing=0.0125", "--set", "geometry.0.min=[-0.0375, 0.0]"]
# The solitary wave at half the spacing, dx = 5 mm (4 particles per wave height), for the runup's convergence
# between two resolutions (the paddle's 0.03 m box holds six wall layers at this spacing).
SOLITARY_FINE = ["--set", "particle_spacing=0.005"]


def wave_runs():
    runs = [Run(name, f"cases/{name}.yaml", note="the case file as it is") for name in WAVE_RUNS]
    # The wave heights of the wavemaker and of the periodic wave scatter from run to run by several percent.
    runs += [m for r in runs if r.name in ("wavemaker", "progressive_wave") for m in roundoff_members(r)]
    runs.append(Run("wavemaker_fine", "cases/wavemaker.yaml", WAVEMAKER_FINE, note="dx = 1/80 m"))
    runs.append(Run("solitary_slope_fine", "cases/solitary_slope.yaml", SOLITARY_FINE, note="dx = 5 mm"))
    runs += [Run(name, case, args, note="shifting study: " + name.rsplit("_", 1)[1])
             for name, case, args in SHIFTING_RUNS]
    return runs


STANDING_LONG = ["--set", "time.end=11.5"]


def group_of(run):
    """Which group of --only a run belongs to."""
    if run.name in {r.name for r in wave_runs()}:
        return "waves"
    if run.name in ("standing_wave", "hydrostatic"):
        return run.name
    if base_name(run.name) == "standing_wave_long":
        return "standing_wave"
    if run.name in [name for name, _, _, _ in IMPACT_RUNS]:
        return "impact"
    return "channel"


def all_runs(only=None):
    """Every validation run, or those of the groups in `only` (a subset of GROUPS)."""
    impact = [Run(name, case, args, note=note) for name, case, args, note in IMPACT_RUNS]
    runs = impact[:1] + _channel_and_still_runs() + wave_runs() + impact[1:]
    # The fine solitary wave is the longest run (about 20 minutes on a shared core): first.
    runs.sort(key=lambda run: run.name != "solitary_slope_fine")
    if only:
        runs = [r for r in runs if group_of(r) in only]
    return runs


def _channel_and_still_runs():
    runs = []
    for case in channel.CASES:
        for n in sorted(CHANNEL_RESOLUTIONS, reverse=True):
            if n == DEFAULT_RESOLUTION:
                runs.append(Run(f"{case}_{n}", f"cases/{case}.yaml", note="the case file as it is"))
            else:
                runs.append(Run(f"{case}_{n}", f"cases/{case}.yaml", channel.resolution_overrides(n),
                                note=f"dx = L/{n}"))
        # The default kernel of isph (Wendland C2, h = 1.3 dx) at the default resolution, for comparison.
        runs.append(Run(f"{case}_{DEFAULT_RESOLUTION}_wendland", f"cases/{case}.yaml",
                        ["--set", "kernel.type=wendland_c2"], note="default kernel"))
        # The pressure solve without the case files' atol workaround, converged to the default rtol: BoomerAMG
        # with a relaxation on the coarsest level instead of Gaussian elimination, with which CG does not break
        # down on the pure-Neumann PPE (docs/validation.md, "Solver problems").
        runs.append(Run(f"{case}_{DEFAULT_RESOLUTION}_converged", f"cases/{case}.yaml",
                        CONVERGED_PPE, note="PPE converged to rtol, no atol"))
    runs.append(Run("standing_wave", "cases/standing_wave.yaml", note="the case file as it is"))
    # Ten periods of the standing wave (the ISPH-core issue's targets: kernel-sum drift over 10 s, period and decay
    # over 10 periods of T = 1.148 s).
    runs.append(Run("standing_wave_long", "cases/standing_wave.yaml", STANDING_LONG, note="ten periods"))
    # Its odd-mode decay rate scatters from run to run by about its own size.
    runs += roundoff_members(runs[-1])
    runs.append(Run("hydrostatic", "cases/hydrostatic.yaml",
                    ["--set", "time.end=10", "--set", "time.output_interval=0.5"], note="run for 10 s"))
    # Longest first (measured wall times on one core, roughly): L/80 channels, standing wave, hydrostatic. The wave
    # cases come after these (all_runs), the longest (wavemaker, 150 s) first.
    order = {"standing_wave_long": -1, "poiseuille_80": 0, "couette_80": 1, "standing_wave": 2, "hydrostatic": 3}
    runs.sort(key=lambda r: order.get(base_name(r.name), 10))
    return runs


def execute(runs, isph, out, jobs, log=sys.stdout):
    """Run every case with OMP_NUM_THREADS=1 (one core per run), `jobs` runs at a time."""
    env = dict(os.environ, OMP_NUM_THREADS="1")

    def one(run):
        os.makedirs(os.path.join(out, run.name), exist_ok=True)
        start = time.monotonic()
        with open(os.path.join(out, run.name + ".log"), "w") as f:
            proc = subprocess.run(run.command(isph, out), stdout=f, stderr=subprocess.STDOUT, env=env)
        run.seconds = time.monotonic() - start
        run.returncode = proc.returncode
        if proc.returncode != 0:
            with open(os.path.join(out, run.name + ".log")) as f:
                run.error = f.read()[-2000:]
        print(f"  {run.name:28s} {'ok' if proc.returncode == 0 else 'FAILED (status %d)' % proc.returncode}"
              f"  {run.seconds:7.1f} s", file=log, flush=True)
        return run

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(one, runs))
