"""tools/bench_levers: measure the speed levers of docs/benchmarks.md ("Levers") one at a time.

  tools/bench_levers                      every lever (about 15 min on a quiet 2-core machine)
  tools/bench_levers --only reuse1,coo    some of them (names as in LEVERS below)
  tools/bench_levers --report             only re-render docs/benchmarks.md (tools/bench_report.py)
  tools/bench_levers --3d                 the 3D lever set instead (levers_3d.py: the BoomerAMG settings on the 3D
                                          dam break, about 15 CPU minutes); --3d --only, --3d --report likewise

Each lever is one run of the main dam break (cases/dam_break.yaml, 10 368 particles) to t = 0.6 s, which takes
in the collapse, the surge and the first impact on the right wall, with one OpenMP thread. A run is compared with
the default settings by numbers that do not depend on how busy the machine is (steps, PPE iterations, number of
BoomerAMG setups) and by the CPU seconds of the process (user + system, from wait4), which depend on it much less
than wall time does. The prediction of each lever was written in LEVERS before it was first measured.

Writes out/bench/levers.json (levers_3d.json with --3d; a copy goes to docs/images/benchmarks/), which
tools/bench_report.py renders. --end T runs every lever to t = T instead (a short run tests the pipeline; the JSON
records the end time).
"""
import argparse
import json
import os
import subprocess
import sys
from typing import NamedTuple

from validation import isph_io

from . import ROOT, levers_3d, report
from .machine import build_info, machine_info
from .measure import parse_log_view, run_measured

# name, what it changes (isph arguments), prediction written before the measurement.
LEVERS = [
    ("default", [], "The reference, the defaults after this study: GMRES (preconditioned on the right) + "
     "BoomerAMG with HMIS coarsening, ext+i interpolation and P_max 4, rtol 1e-8, hierarchy reused for up to 5 "
     "steps, row-by-row assembly with exact preallocation, reorder every 10 steps, cfl 0.25."),
    ("falgout", ["-ppe_pc_hypre_boomeramg_coarsen_type", "Falgout", "-ppe_pc_hypre_boomeramg_interp_type",
                 "classical", "-ppe_pc_hypre_boomeramg_P_max", "0"],
     "hypre's own defaults (Falgout coarsening, classical interpolation, no truncation), isph's first choice: a "
     "higher operator complexity on the PPE's 20-nonzero rows, so dearer setups and V-cycles for similar "
     "iterations; predicted 10-30% slower in the solve than HMIS."),
    ("reuse1", ["--set", "pressure_solver.reuse_preconditioner=1"],
     "Rebuilding the hierarchy every step (the first implementation): PCSetUp is about as dear as the CG "
     "iterations, so the solve stage costs 1.5x and the step about 1.3x the default, with about 25% fewer "
     "iterations."),
    ("reuse10", ["--set", "pressure_solver.reuse_preconditioner=10"],
     "Up to 10 steps: the reorder every 10 steps and the iteration-growth trigger already force most rebuilds "
     "before 10 solves, so within 5% of the default."),
    ("coo", ["-ppe_assembly", "coo"],
     "COO assembly (MatSetPreallocationCOO + MatSetValuesCOO) instead of rows with exact preallocation: the "
     "pattern changes every step, so PETSc must sort the pairs every step; no faster than rows, probably slower."),
    ("pmis", ["-ppe_pc_hypre_boomeramg_coarsen_type", "PMIS"],
     "PMIS instead of HMIS: coarser, cheaper setup, more iterations; slower than HMIS in 2D."),
    ("aggressive", ["-ppe_pc_hypre_boomeramg_agg_nl", "1"],
     "One level of aggressive coarsening on top of HMIS: much cheaper setup, but iterations nearly double; "
     "a net loss once the setup is reused."),
    ("threshold05", ["-ppe_pc_hypre_boomeramg_strong_threshold", "0.5"],
     "Strong threshold 0.5 (0.25 is hypre's advice for 2D): more, denser coarse levels; more setup work, "
     "similar iterations; slower."),
    ("smoother_fb", ["-ppe_pc_hypre_boomeramg_relax_type_down", "SOR/Jacobi",
                     "-ppe_pc_hypre_boomeramg_relax_type_up", "backward-SOR/Jacobi"],
     "Forward hybrid Gauss-Seidel on the way down and backward on the way up instead of PETSc's symmetric "
     "SOR/Jacobi on both (which PETSc picks so that CG gets a symmetric preconditioner; GMRES does not need one): "
     "half the smoothing work per V-cycle, so PCApply about 35% cheaper per application, 10-20% more "
     "iterations; the solve stage about 20% below default."),
    ("aggressive_fb", ["-ppe_pc_hypre_boomeramg_agg_nl", "1", "-ppe_pc_hypre_boomeramg_relax_type_down",
                       "SOR/Jacobi", "-ppe_pc_hypre_boomeramg_relax_type_up", "backward-SOR/Jacobi"],
     "Aggressive coarsening with the forward/backward smoother (measured after smoother_fb, 0.78 x, and "
     "aggressive, 0.84 x; in 3D the pair gave 0.56 x): the savings multiply roughly, about 0.65-0.7 x default."),
    ("rtol1e-6", ["-ppe_ksp_rtol", "1e-6"],
     "rtol 1e-6: each solve needs about 2 fewer CG iterations (from the previous pressure, 7 iterations reach "
     "1e-8), so about 25% less in KSPSolve; kept only if every validation stays within its tolerance."),
    ("noreorder", ["--set", "neighbours.reorder_interval=0"],
     "No reordering by cell: at 10k particles everything fits in the 512 KiB L2 cache, so neighbour search and "
     "assembly slow down by less than 10% here (the effect grows with N); fewer rebuilds, as reuse is no "
     "longer cut at reorders."),
    ("cfl0.4", ["--set", "time.cfl=0.4"],
     "time.cfl 0.4 instead of 0.25: 1.6x fewer steps; each step's PPE slightly harder (2-3 more iterations); "
     "stable up to the impact, but the collision model does more work."),
]

# Levers that change the accuracy of the solution, not only its cost: with --validate, the fast validation tests
# (ctest -L validation) are run with the lever's PETSc options in PETSC_OPTIONS, and the result is recorded.
ACCURACY_LEVERS = {"rtol1e-6", "default", "falgout"}

# What was decided from the measurements (docs/benchmarks.md renders these after the table). The measured noise of
# the "solve per step" column is the difference between `coo` and `default`, which do the same solver work.
DECISIONS = {
    "default": "The reference of this measurement (build 96ef3c5, wall rows kept from step to step): 11.15 "
               "iterations per solve, 359 setups in 1140 steps (a hierarchy lasts about 3 steps: reorders every 10 "
               "steps, frames, the growth trigger). Taken from this study into the code defaults afterwards: the "
               "forward/backward smoother (smoother_fb).",
    "falgout": "Not taken: 1.11 x the solve per step of HMIS, more iterations (12.08).",
    "reuse1": "Not taken: rebuilding every step costs 1.40 x the solve; reuse is the largest single saving.",
    "reuse10": "Not taken: 0.99 x, within the noise (reorders, frames and the growth trigger end most hierarchies "
               "before 5 solves).",
    "coo": "Not taken: the same solver work as rows (1.03 x, the noise of this column), and the option stays "
           "available as -ppe_assembly coo.",
    "pmis": "Not taken: 0.95 x, near the noise, with more iterations per solve (11.55).",
    "aggressive": "Not taken on its own: 0.84 x, but 15.5 iterations per solve (+39 %), which grow with N.",
    "threshold05": "Not taken: 1.18 x the solve.",
    "smoother_fb": "Taken (solvers/pressure_solver.cpp): 0.78 x the solve per step, 11.87 iterations (+6 %); the "
                   "prediction (about 0.8 x) held. Not used when the user asks for CG (-ppe_ksp_type cg), which "
                   "needs a symmetric preconditioner.",
    "aggressive_fb": "Not taken in 2D: 0.65 x (prediction 0.65-0.7 x), but 17.2 iterations per solve (+54 %) at "
                     "10k particles, and aggressive coarsening's iterations grow with N; taken in 3D (levers_3d). "
                     "Measured again by hand (build 53fccbc, 1 rank, two rounds each): the classic dam break to "
                     "t = 0.3 s 0.78 x the solve stage (11.5 -> 17.0 iterations), the 640k dam break over 25 steps "
                     "0.79-0.81 x (5.9 -> 8.8 iterations), so the iterations grow by half at 25k and at 640k alike; "
                     "but the whole classic dam break on 2 ranks only 0.95 x (195.8 against 205.4 s, 18.1 against "
                     "12.3 iterations: each iteration costs messages there), and mpi_dam_break_np4 then fails its "
                     "tolerance derived from the solver's (tests/integration/check_parallel.py: 6.5e-6 m against "
                     "1.6e-6 m at t = 0.15 s; the first solve's 14 iterations make the derived factor 7.5 instead "
                     "of 80). Still not the 2D default: -ppe_pc_hypre_boomeramg_agg_nl 1 is the user's lever.",
    "rtol1e-6": "Not taken: 0.85 x, and it changes the answer, not only the cost (with the earlier Falgout "
                "settings the same rtol failed hydrostatic_10s_narrow: max speed 1.46e-3 sqrt(g H) against its "
                "1e-3 limit).",
    "noreorder": "Not taken: 0.93 x here, where 10k particles fit in cache; the reorder is what keeps neighbour "
                 "loops streaming at large N.",
    "cfl0.4": "Not taken: 0.83 x the solve over the run, but the coarse dam break at time.cfl=0.4 let a fluid "
              "particle out of the tank at t = 0.54 s in an earlier build (tests/integration/run_and_check.sh "
              "build/isph /usr/bin/python3 tests/integration/check_run.py /tmp/cfl dam_break '1.61 0.02' "
              "cases/dam_break.yaml --set particle_spacing=0.02 --set time.end=0.6 --set time.output_interval=0.02 "
              "--set time.cfl=0.4).",
}

CASE = "cases/dam_break.yaml"
END_TIME = 0.6


class LeverSet(NamedTuple):
    """One set of levers on one case: what is run, where its runs and its JSON file go, and how it is read."""
    command: str           # the tools/bench_levers command that measures the set
    json_name: str         # in the work directory (out/bench/)
    run_dir: str           # the runs' output directories, one per lever, below the work directory
    case: str
    case_args: list        # isph arguments of every run of the set (besides time.end and the output switches)
    end_time: float
    levers: list           # (name, isph arguments, prediction)
    decisions: dict        # name -> what the measurement showed
    accuracy_levers: set   # checked against the fast validation tests with --validate
    noise_twin: str        # a lever that does exactly the solver work of default: its difference is the noise


SET_2D = LeverSet("tools/bench_levers", "levers.json", "levers", CASE, [], END_TIME, LEVERS, DECISIONS,
                  ACCURACY_LEVERS, "coo")
SET_3D = LeverSet("tools/bench_levers --3d", "levers_3d.json", "levers_3d", levers_3d.CASE, levers_3d.CASE_ARGS,
                  levers_3d.END_TIME, levers_3d.LEVERS_3D, levers_3d.DECISIONS_3D, set(), "default_again")


def measure(name, args, isph, work, lever_set, end_time):
    """One run of the set's case with the lever's arguments, with its CPU time and what collect() reads."""
    out = os.path.join(work, lever_set.run_dir, name)
    os.makedirs(out, exist_ok=True)
    cmd = [isph, "run", lever_set.case, "--out", out, *lever_set.case_args, "--set", f"time.end={end_time}",
           "--set", "output.frames=false", "--set", "time.output_interval=1000", "-log_view", *args]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_MCA_btl="self,vader")
    m = run_measured(cmd, env, os.path.join(out, "stdout.txt"), os.path.join(out, "stderr.txt"), cwd=ROOT)
    record = {"name": name, "args": args, "command": " ".join(["OMP_NUM_THREADS=1", "build/isph", *cmd[1:]]),
              "returncode": m["returncode"], "cpu_seconds": m["cpu_seconds"], "wall_seconds": m["wall_seconds"],
              "other_load_cores": m["other_load_cores"]}
    if m["returncode"] != 0:
        with open(os.path.join(out, "stderr.txt")) as f:
            record["error"] = f.read()[-600:]
        return record
    record.update(collect(out))
    return record


def collect(out):
    """The load-independent counts and the PETSc event times of one lever run, from its output directory."""
    summary = isph_io.summary(out)
    rows = isph_io.log_rows(out)
    with open(os.path.join(out, "stdout.txt")) as f:
        events = parse_log_view(f.read())
    return dict(
        steps=summary["steps"],
        n_particles=summary["n_particles"]["fluid"] + summary["n_particles"]["wall"],
        ppe_iterations_total=int(sum(r["ksp_iterations"] for r in rows)),
        ppe_iterations_mean=sum(r["ksp_iterations"] for r in rows) / max(len(rows), 1),
        amg_setups=events.get("PCSetUp", (0, 0.0))[0],
        pcsetup_seconds=events.get("PCSetUp", (0, 0.0))[1],
        kspsolve_seconds=events.get("KSPSolve", (0, 0.0))[1],
        matmult_count=events.get("MatMult", (0, 0.0))[0],
        matmult_seconds=events.get("MatMult", (0, 0.0))[1],
        stage_seconds=summary.get("stage_seconds", {}),
        loop_seconds=summary["wall_seconds"])


def validate(args):
    """Run the fast validation tests with the lever's PETSc options; return the names of the failed tests."""
    env = dict(os.environ, PETSC_OPTIONS=" ".join(args))
    proc = subprocess.run(["ctest", "--test-dir", os.path.join(ROOT, "build"), "-L", "validation", "-E", "waves",
                           "-j2"], env=env, capture_output=True, text=True)
    failed = [line.split(" - ")[1].split()[0] for line in proc.stdout.splitlines() if " - " in line and
              "(Failed)" in line]
    lines = [line for line in proc.stdout.splitlines() if "tests passed" in line]
    return {"petsc_options": env["PETSC_OPTIONS"], "failed": failed, "summary": lines[0] if lines else ""}


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--only", default="", help="comma-separated lever names")
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    parser.add_argument("--report", action="store_true")
    parser.add_argument("--validate", action="store_true", help="also run the fast validation tests for the "
                        "levers that change accuracy (needs the tests built in build/)")
    parser.add_argument("--3d", dest="three_d", action="store_true",
                        help="the 3D lever set (levers_3d.py) instead of the 2D one")
    parser.add_argument("--end", type=float, default=None,
                        help="run every lever to this time instead of the set's end time (a short pipeline test)")
    return parser.parse_args()


def header(lever_set, end_time, isph):
    """What levers.json says about its set besides the records: the report renders from these alone."""
    return {"command": lever_set.command, "case": lever_set.case, "case_args": lever_set.case_args,
            "end_time": end_time, "noise_twin": lever_set.noise_twin, "machine": machine_info(),
            "build": build_info(isph)}


def recollect(path, out, lever_set):
    """--report: re-read every run's files (the counts and times are recomputed, the measured CPU time kept) and
    the decisions of the set into its JSON file."""
    levers = json.load(open(path))
    names = [name for name, _, _ in lever_set.levers]
    levers["records"] = [r for r in levers["records"] if r["name"] in names]
    for rec in levers["records"]:
        rec["decision"] = lever_set.decisions.get(rec["name"], "")
        run = os.path.join(out, lever_set.run_dir, rec["name"])
        if rec["returncode"] == 0 and os.path.exists(os.path.join(run, "summary.json")):
            rec.update(collect(run))
    with open(path, "w") as f:
        json.dump(levers, f, indent=1)


def measure_levers(args, path, lever_set):
    """Measure the chosen levers (all by default) and merge them into the set's JSON file, in the set's order."""
    isph = os.path.join(ROOT, "build", "isph")
    if not os.access(isph, os.X_OK):
        sys.exit("tools/bench_levers: build/isph not found: run tools/setup first")
    order = [name for name, _, _ in lever_set.levers]
    chosen = [x for x in args.only.split(",") if x] or order
    unknown = set(chosen) - set(order)
    if unknown:
        sys.exit(f"tools/bench_levers: unknown lever(s) {sorted(unknown)}")
    end_time = lever_set.end_time if args.end is None else args.end
    old = json.load(open(path)) if os.path.exists(path) else {}
    # Records of another end time are not comparable with these: a set is measured at one end time.
    old = {r["name"]: r for r in old.get("records", [])} if old.get("end_time") == end_time else {}
    for name, lever_args, prediction in lever_set.levers:
        if name not in chosen:
            continue
        print(f"tools/bench_levers: {name} ...", flush=True)
        rec = measure(name, lever_args, isph, args.out, lever_set, end_time)
        rec["prediction"] = prediction
        rec["decision"] = lever_set.decisions.get(name, "")
        if args.validate and name in lever_set.accuracy_levers:
            rec["validation"] = validate(lever_args)
        old[name] = rec
        print(f"  cpu {rec['cpu_seconds']:.1f} s, steps {rec.get('steps')}, iterations "
              f"{rec.get('ppe_iterations_total')}, AMG setups {rec.get('amg_setups')}", flush=True)
    records = sorted((r for r in old.values() if r["name"] in order), key=lambda r: order.index(r["name"]))
    os.makedirs(args.out, exist_ok=True)
    with open(path, "w") as f:
        json.dump(dict(header(lever_set, end_time, isph), records=records), f, indent=1)


def main():
    args = parse_args()
    lever_set = SET_3D if args.three_d else SET_2D
    path = os.path.join(args.out, lever_set.json_name)
    if args.report and os.path.exists(path):
        recollect(path, args.out, lever_set)
    if not args.report:
        measure_levers(args, path, lever_set)
    report.render(args.out, ROOT)
    print(f"tools/bench_levers: wrote {path} and docs/benchmarks.md")
