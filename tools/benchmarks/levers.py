"""tools/bench_levers: measure the speed levers of docs/benchmarks.md ("Levers") one at a time.

  tools/bench_levers                      every lever (about 15 min on a quiet 2-core machine)
  tools/bench_levers --only reuse1,coo    some of them (names as in LEVERS below)
  tools/bench_levers --report             only re-render docs/benchmarks.md (tools/bench_report.py)

Each lever is one run of the main dam break (cases/dam_break.yaml, 10 368 particles) to t = 0.6 s, which takes
in the collapse, the surge and the first impact on the right wall, with one OpenMP thread. A run is compared with
the default settings by numbers that do not depend on how busy the machine is (steps, PPE iterations, number of
BoomerAMG setups) and by the CPU seconds of the process (user + system, from wait4), which depend on it much less
than wall time does. The prediction of each lever was written in LEVERS before it was first measured.

Writes out/bench/levers.json (a copy goes to docs/images/benchmarks/), which tools/bench_report.py renders.
"""
import argparse
import json
import os
import subprocess
import sys

from validation import isph_io

from . import ROOT, report
from .machine import build_info, machine_info
from .measure import parse_log_view, run_measured

# name, what it changes (isph arguments), prediction written before the measurement.
LEVERS = [
    ("default", [], "The reference, the defaults after this study: CG + BoomerAMG with HMIS coarsening, ext+i "
     "interpolation and P_max 4, rtol 1e-8, hierarchy reused for up to 5 steps, row-by-row assembly with exact "
     "preallocation, reorder every 10 steps, cfl 0.25."),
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
    "default": "Taken: HMIS + ext+i + P_max 4 and reuse for up to 5 steps are the code defaults "
               "(solvers/pressure_solver.cpp).",
    "falgout": "Not taken: 1.2x the solve of HMIS, with more iterations, beyond the noise.",
    "reuse1": "Not taken: rebuilding every step costs 1.6x the solve; reuse is the largest single saving.",
    "reuse10": "Not taken: no different from 5 (reorders and the growth trigger cut most hierarchies earlier).",
    "coo": "Not taken: the same work as rows (the difference is within the noise), and the option stays "
           "available as -ppe_assembly coo.",
    "pmis": "Not taken: within the noise of HMIS, with more iterations per solve.",
    "aggressive": "Not taken: within the noise of the default per step, but twice the iterations, which scale "
                  "worse with N.",
    "threshold05": "Not taken: 1.3x the solve.",
    "rtol1e-6": "Not taken, although the fast validations pass with it here: 0.88x is a small gain, and with the "
                "earlier Falgout settings the same rtol failed hydrostatic_10s_narrow (max speed 1.46e-3 "
                "sqrt(g H) against its 1e-3 limit), so the margin is too thin to make it the default.",
    "noreorder": "Not taken: no gain at 10k particles (within the noise), where everything fits in cache; the "
                 "reorder is what keeps neighbour loops streaming at large N.",
    "cfl0.4": "Not taken: 0.83x the solve over the run, but the coarse dam break (the dam_break_isph_short check "
              "at time.cfl=0.4) lets a fluid particle out of the tank at t = 0.54 s: "
              "tests/integration/run_and_check.sh build/isph /usr/bin/python3 tests/integration/check_run.py "
              "/tmp/cfl dam_break '1.61 0.02' cases/dam_break.yaml --set particle_spacing=0.02 "
              "--set time.end=0.6 --set time.output_interval=0.02 --set time.cfl=0.4 fails.",
}

CASE = "cases/dam_break.yaml"
END_TIME = 0.6

def measure(name, args, isph, work):
    out = os.path.join(work, "levers", name)
    os.makedirs(out, exist_ok=True)
    cmd = [isph, "run", CASE, "--out", out, "--set", f"time.end={END_TIME}", "--set", "output.frames=false",
           "--set", "time.output_interval=1000", "-log_view", *args]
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
    return parser.parse_args()


def recollect(path, out):
    """--report: re-read every run's files (the counts and times are recomputed, the measured CPU time kept) and
    the decisions of DECISIONS into levers.json."""
    levers = json.load(open(path))
    names = [name for name, _, _ in LEVERS]
    levers["records"] = [r for r in levers["records"] if r["name"] in names]
    for rec in levers["records"]:
        rec["decision"] = DECISIONS.get(rec["name"], "")
        run = os.path.join(out, "levers", rec["name"])
        if rec["returncode"] == 0 and os.path.exists(os.path.join(run, "summary.json")):
            rec.update(collect(run))
    with open(path, "w") as f:
        json.dump(levers, f, indent=1)


def measure_levers(args, path):
    """Measure the chosen levers (all by default) and merge them into levers.json, in the order of LEVERS."""
    isph = os.path.join(ROOT, "build", "isph")
    if not os.access(isph, os.X_OK):
        sys.exit("tools/bench_levers: build/isph not found: run tools/setup first")
    chosen = [x for x in args.only.split(",") if x] or [name for name, _, _ in LEVERS]
    unknown = set(chosen) - {name for name, _, _ in LEVERS}
    if unknown:
        sys.exit(f"tools/bench_levers: unknown lever(s) {sorted(unknown)}")
    old = {r["name"]: r for r in json.load(open(path))["records"]} if os.path.exists(path) else {}
    for name, lever_args, prediction in LEVERS:
        if name not in chosen:
            continue
        print(f"tools/bench_levers: {name} ...", flush=True)
        rec = measure(name, lever_args, isph, args.out)
        rec["prediction"] = prediction
        rec["decision"] = DECISIONS.get(name, "")
        if args.validate and name in ACCURACY_LEVERS:
            rec["validation"] = validate(lever_args)
        old[name] = rec
        print(f"  cpu {rec['cpu_seconds']:.1f} s, steps {rec.get('steps')}, iterations "
              f"{rec.get('ppe_iterations_total')}, AMG setups {rec.get('amg_setups')}", flush=True)
    order = [name for name, _, _ in LEVERS]
    records = sorted((r for r in old.values() if r["name"] in order), key=lambda r: order.index(r["name"]))
    os.makedirs(args.out, exist_ok=True)
    with open(path, "w") as f:
        json.dump({"case": CASE, "end_time": END_TIME, "machine": machine_info(),
                   "build": build_info(isph), "records": records}, f, indent=1)


def main():
    args = parse_args()
    path = os.path.join(args.out, "levers.json")
    if args.report and os.path.exists(path):
        recollect(path, args.out)
    if not args.report:
        measure_levers(args, path)
    report.render(args.out, ROOT)
    print(f"tools/bench_levers: wrote {path} and docs/benchmarks.md")
