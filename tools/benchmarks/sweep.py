"""tools/bench: cost benchmark of isph (2D and 3D dam break at growing N, the AMG floor, time to solution).

Usage (from anywhere; paths are relative to the repository):

    tools/bench                  full run: dam break at ~10k, 40k, 160k, 640k (and 1M if memory allows) particles,
                                 1 vs 2 OpenMP threads at 160k, the 3D dam break at dx = 0.04 and 0.02 m (43k and
                                 205k particles), the classic dam break to t = 1 s (1 and 2 threads)
    tools/bench --quick          only the two smallest sizes, the 3D dam break at 0.04 m only, no classic run (a few
                                 minutes): tests the pipeline
    tools/bench --only-3d        only the 3D part of the size sweep (the 3D dam break at 0.04 and 0.02 m and its
                                 floor); --no-3d leaves it out of the other modes
    tools/bench --classic        only the classic dam break (cases/dam_break_classic.yaml, 20k fluid particles, t = 1 s)
    tools/bench --report         only re-render docs/benchmarks.md and the plots from the JSON files of the last runs
    tools/bench --parallel       only the MPI runs (tools/benchmarks/parallel.py): strong and weak scaling 1 -> 2 ranks
                                 at 640k particles, the classic dam break on 2 ranks

Everything ends up in the work directory (default out/bench/):
    bench.json       the list of records, one per size (the format of docs/benchmarks.md, "bench.json")
    bench_run.json   how and where the size sweep ran (machine, versions, load, thread comparison, floor details)
    bench_3d.json    the 3D part of the size sweep: how and where it ran, and its records (the bench.json format)
    classic.json     the time-to-solution run
    runs/...         the isph output directories and logs of every run
and then docs/benchmarks.md, docs/images/benchmarks/*.png and a copy of the three JSON files in
docs/images/benchmarks/ are regenerated from them (tools/bench_report.py). --no-doc leaves docs/ alone.

Method, per size (see docs/benchmarks.md for the reasoning):
  * the time step is fixed, dt = time.cfl * h / U with U = 2 sqrt(g H) (the dam-break front speed, H = 0.3 m),
    through time.dt_max, so that a run to time.end = k dt takes exactly k steps;
  * run A takes the W warm-up steps, run B the W + S steps; per-stage costs of the S measured steps are
    B.stage_seconds - A.stage_seconds (summary.json), the per-step cost is the mean of B's log.csv step_seconds
    over the S measured steps, PPE iterations their mean ksp_iterations;
  * peak RSS is the run-B process's ru_maxrss (wait4); nnz per row from -ppe_ksp_view_mat ::ascii_info in run A;
  * the floor is build/tools/bench_floor with the PPE's mean number of unknowns over run A's solves (CG +
    BoomerAMG, same rtol, zero guess): the 5-point Laplacian for the 2D sizes, the 7-point one (-dim 3) for 3D.
The 3D sizes are cases/dam_break_3d.yaml as it is (the SPHERIC dam break with the obstacle) at the spacings of
--spacings-3d, with U = 2 sqrt(g 0.55 m) for its column; they run in the same invocation as the 2D sizes, so that
the two step / floor ratios are measured under the same conditions.
"""
import argparse
import datetime
import json
import os
import shutil
import subprocess
import sys
import time

from validation import isph_io

from . import ROOT, STAGES, parallel, report
from .dam_break import (CASE, CASE_3D, CLASSIC_CASE, FRONT_SPEED, FRONT_SPEED_3D, SPACINGS_3D, dam_break_counts,
                        fixed_dt, spacing_for)
from .machine import build_info, machine_info, meminfo, now, write_json
from .measure import parse_log_view, parse_mat_info, run_measured

FULL_SIZES = [10_000, 40_000, 160_000, 640_000]
BIG_SIZE = 1_000_000
# isph's own memory estimate for 2D (docs/case-files.md, geometry checks); a size runs only if this many bytes per
# particle, times 1.5, fits in MemAvailable.
ESTIMATE_BYTES_PER_PARTICLE = 2500


def log(msg):
    print(f"[bench {datetime.datetime.now():%H:%M:%S}] {msg}", flush=True)


class Bench:
    def __init__(self, args):
        self.args = args
        self.work = os.path.abspath(args.out)
        self.runs = os.path.join(self.work, "runs")
        os.makedirs(self.runs, exist_ok=True)
        self.bin = os.path.join(self.work, "bin")
        self.isph = None
        self.floor = None

    # -----------------------------------------------------------------------------------------------------------
    def prepare_binaries(self):
        build = os.path.join(ROOT, "build")
        if not self.args.no_build:
            if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
                subprocess.run(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release"], check=True,
                               stdout=subprocess.DEVNULL)
            log("building isph and bench_floor (cmake --build build --target isph bench_floor)")
            subprocess.run(["cmake", "--build", build, "-j2", "--target", "isph", "bench_floor"], check=True,
                           stdout=subprocess.DEVNULL)
        # Snapshot the binaries: a rebuild by someone else during the run must not change what is measured.
        os.makedirs(self.bin, exist_ok=True)
        for src, name in ((os.path.join(build, "isph"), "isph"),
                          (os.path.join(build, "tools", "bench_floor"), "bench_floor")):
            if not os.path.exists(src):
                sys.exit(f"tools/bench: {src} not found: build first (cd build && cmake .. && make -j2)")
            shutil.copy2(src, os.path.join(self.bin, name))
        self.isph = os.path.join(self.bin, "isph")
        self.floor = os.path.join(self.bin, "bench_floor")

    def env(self, threads):
        e = dict(os.environ)
        e["OMP_NUM_THREADS"] = str(threads)
        e.setdefault("OMP_PROC_BIND", "false")
        # One MPI process; keep Open MPI from warning about the singleton on a machine without a network.
        e.setdefault("OMPI_MCA_btl", "self,vader")
        # mpirun as root (CI containers, this machine) needs these.
        e.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        e.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        return e

    # -----------------------------------------------------------------------------------------------------------
    def mpi_prefix(self, ranks):
        """The launcher for `ranks` MPI processes (nothing for one: a singleton run, as everywhere else)."""
        return [] if ranks == 1 else ["mpirun", "-np", str(ranks)]

    def isph_run(self, tag, dx, dt, steps, threads, extra_petsc, with_mat_info=False, ranks=1, case=CASE):
        out = os.path.join(self.runs, tag)
        os.makedirs(out, exist_ok=True)
        cmd = self.mpi_prefix(ranks) + [self.isph, "run", case, "--out", out,
               "--set", f"particle_spacing={dx!r}",
               "--set", f"time.dt_max={dt!r}",
               "--set", f"time.end={steps * dt!r}",
               "--set", "time.output_interval=1000",
               "--set", "output.frames=false",
               "--set", "output.probe_interval=1000",
               "-log_view"]
        for kv in self.args.isph_set:
            cmd += ["--set", kv]
        if with_mat_info:
            cmd += ["-ppe_ksp_view_mat", "::ascii_info"]
        cmd += extra_petsc
        m = run_measured(cmd, self.env(threads), os.path.join(out, "stdout.txt"), os.path.join(out, "stderr.txt"))
        if m["returncode"] != 0:
            with open(os.path.join(out, "stderr.txt")) as f:
                tail = f.read()[-2000:]
            sys.exit(f"tools/bench: isph failed (status {m['returncode']}) in {out}:\n{tail}\ncommand: {' '.join(cmd)}")
        summary = isph_io.summary(out)
        with open(os.path.join(out, "stdout.txt")) as f:
            stdout = f.read()
        m.update(summary=summary, log=isph_io.log_rows(out),
                 log_view=parse_log_view(stdout), mat_info=parse_mat_info(stdout) if with_mat_info else [],
                 command=cmd, dir=out)
        if summary["steps"] != steps:
            sys.exit(f"tools/bench: {out}: expected {steps} steps, isph took {summary['steps']}")
        return m

    def floor_run(self, n_unknowns, extra, dim=2):
        cmd = [self.floor, "-n", str(n_unknowns), "-dim", str(dim), "-repeat", str(self.args.floor_repeat),
               "-min_seconds", "2"] + extra
        out = os.path.join(self.runs, f"floor_{n_unknowns}" if dim == 2 else f"floor_{dim}d_{n_unknowns}")
        os.makedirs(out, exist_ok=True)
        m = run_measured(cmd, self.env(1), os.path.join(out, "stdout.txt"), os.path.join(out, "stderr.txt"))
        if m["returncode"] != 0:
            sys.exit(f"tools/bench: bench_floor failed in {out}")
        with open(os.path.join(out, "stdout.txt")) as f:
            res = json.loads(f.read().strip().splitlines()[-1])
        res["peak_rss_bytes"] = m["peak_rss_bytes"]
        res["other_load_cores"] = m["other_load_cores"]
        res["command"] = [os.path.relpath(cmd[0], ROOT)] + cmd[1:]
        return res

    # -----------------------------------------------------------------------------------------------------------
    def measure_size(self, target, threads=1, extra_petsc=(), tag_suffix=""):
        """The scaled 2D dam break at about `target` particles."""
        dx = spacing_for(target)
        dt = fixed_dt(dx, FRONT_SPEED)
        n_fluid, n_wall = dam_break_counts(dx)
        log(f"size ~{target}: dx = {dx:.6g} m, {n_fluid} fluid + {n_wall} wall particles, dt = {dt:.4g} s, "
            f"{threads} thread(s)")
        return self.measure_case(f"n{target}_t{threads}{tag_suffix}", CASE, dx, dt, threads, extra_petsc, target)

    def measure_case(self, tag, case, dx, dt, threads=1, extra_petsc=(), target=None):
        """`case` at spacing dx and fixed step dt: warm-up run A, measured run B, and the record from both."""
        a = self.args
        log(f"  warm-up run ({a.warmup} steps)")
        run_a = self.isph_run(tag + "_warm", dx, dt, a.warmup, threads, list(extra_petsc), with_mat_info=True,
                              case=case)
        log(f"  measured run ({a.warmup} + {a.steps} steps)")
        run_b = self.isph_run(tag + "_meas", dx, dt, a.warmup + a.steps, threads, list(extra_petsc), case=case)
        rec = size_record(a, target, threads, extra_petsc, dx, dt, run_a, run_b)
        rec["case"] = os.path.relpath(case, ROOT)
        log(f"  {rec['seconds_per_step']:.3f} s/step, {rec['seconds_per_particle_step'] * 1e6:.2f} us/particle-step, "
            f"ksp {rec['ppe_iterations_mean']:.1f}, nnz/row {rec['ppe_nnz_per_row']:.1f}, "
            f"peak RSS {rec['peak_rss_bytes'] / 2**20:.0f} MiB, other load {run_b['other_load_cores']:.2f} cores")
        return rec

    def add_floor(self, rec, extra):
        """The floor for the record's PPE: as many unknowns as its mean over run A's solves, the Laplacian of the
        record's dimension (5-point in 2D, 7-point in 3D)."""
        dim = rec["dimension"]
        n = round(rec["ppe_unknowns_mean"])
        log(f"  floor: CG + BoomerAMG, {2 * dim + 1}-point Laplacian, {n} unknowns")
        fl = self.floor_run(n, extra, dim)
        rec["floor_seconds_per_unknown"] = fl["seconds_per_unknown"]
        rec["floor_iterations"] = fl["iterations"]
        rec["floor_setup_seconds_per_unknown"] = fl["setup_seconds_per_unknown"]
        rec["floor_solve_seconds_per_unknown"] = fl["solve_seconds_per_unknown"]
        rec["floor"] = fl
        log(f"  floor {fl['seconds_per_unknown'] * 1e6:.3f} us/unknown ({fl['iterations']} iterations)")

    # -----------------------------------------------------------------------------------------------------------
    def sweep(self):
        a = self.args
        sizes = a.sizes
        mem_avail = meminfo().get("MemAvailable", 0)
        if a.big:
            need = BIG_SIZE * ESTIMATE_BYTES_PER_PARTICLE * 1.5
            if need < mem_avail:
                sizes = sizes + [BIG_SIZE]
            else:
                log(f"skipping {BIG_SIZE} particles: needs about {need / 2**30:.1f} GiB, "
                    f"{mem_avail / 2**30:.1f} GiB available")
        records = []
        load_before = os.getloadavg()
        started = now()
        t0 = time.monotonic()
        for target in sizes:
            rec = self.measure_size(target, 1, a.petsc)
            self.add_floor(rec, a.floor_options)
            records.append(rec)
        threads = None
        if a.threads_size:
            rec2 = self.measure_size(a.threads_size, 2, a.petsc)
            one = next((r for r in records if r["target"] == a.threads_size), None)
            if one is None:
                one = self.measure_size(a.threads_size, 1, a.petsc)
            threads = {"target": a.threads_size, "n_particles": rec2["n_particles"], "one_thread": strip(one),
                       "two_threads": strip(rec2)}
        run = self.run_info(started, t0, load_before, FRONT_SPEED)
        run["threads"] = threads
        write_json(os.path.join(self.work, "bench.json"), records)
        write_json(os.path.join(self.work, "bench_run.json"), run)
        log(f"wrote {os.path.join(self.work, 'bench.json')}")

    def sweep_3d(self):
        """The 3D part of the size sweep: cases/dam_break_3d.yaml at each of --spacings-3d, one thread, measured as
        the 2D sizes (measure_case), each against the 7-point floor. Writes bench_3d.json: the run description
        of bench_run.json with the records of bench.json under "records"."""
        a = self.args
        load_before = os.getloadavg()
        started = now()
        t0 = time.monotonic()
        records = []
        for dx in a.spacings_3d:
            dt = fixed_dt(dx, FRONT_SPEED_3D)
            log(f"3D dam break: dx = {dx:.6g} m, dt = {dt:.4g} s, 1 thread")
            rec = self.measure_case(f"3d_dx{dx * 1e3:g}mm_t1", CASE_3D, dx, dt, 1, a.petsc)
            self.add_floor(rec, a.floor_options)
            records.append(rec)
        run = self.run_info(started, t0, load_before, FRONT_SPEED_3D)
        run["records"] = records
        write_json(os.path.join(self.work, "bench_3d.json"), run)
        log(f"wrote {os.path.join(self.work, 'bench_3d.json')}")

    def run_info(self, started, t0, load_before, front_speed):
        """How and where a part of the size sweep ran. `invocation_started` is the same for every part of one
        tools/bench command, which is how the report knows that the 2D and 3D ratios were measured together."""
        a = self.args
        return {
            "kind": "quick" if a.quick else ("custom" if a.custom else "full"),
            "command": " ".join(["tools/bench"] + sys.argv[1:]),
            "invocation_started": self.started,
            "started": started,
            "finished": now(),
            "elapsed_seconds": time.monotonic() - t0,
            "loadavg_before": load_before,
            "loadavg_after": os.getloadavg(),
            "warmup_steps": a.warmup,
            "steps": a.steps,
            "petsc_options": a.petsc,
            "isph_set": a.isph_set,
            "floor_options": a.floor_options,
            "front_speed": front_speed,
            "machine": machine_info(),
            "build": build_info(self.isph),
        }

    # -----------------------------------------------------------------------------------------------------------
    def classic(self):
        results = []
        for threads in self.args.classic_threads:
            out = os.path.join(self.runs, f"classic_t{threads}")
            os.makedirs(out, exist_ok=True)
            cmd = [self.isph, "run", CLASSIC_CASE, "--out", out] + self.args.petsc
            log(f"classic dam break (0.01 m, t = 1 s), {threads} thread(s)")
            m = run_measured(cmd, self.env(threads), os.path.join(out, "stdout.txt"),
                             os.path.join(out, "stderr.txt"))
            if m["returncode"] != 0:
                sys.exit(f"tools/bench: the classic dam break failed (status {m['returncode']}) in {out}")
            s = isph_io.summary(out)
            steps = isph_io.log_rows(out)
            r = {
                "omp_threads": threads,
                "process_wall_seconds": m["wall_seconds"],
                "loop_wall_seconds": s["wall_seconds"],
                "steps": s["steps"],
                "sim_time": s["sim_time"],
                "n_fluid": s["n_particles"]["fluid"],
                "n_wall": s["n_particles"]["wall"],
                "ppe_iterations_mean": s["ksp_iterations"]["mean"],
                "ppe_iterations_max": s["ksp_iterations"]["max"],
                "stage_seconds": s["stage_seconds"],
                "dt_min": min(x["dt"] for x in steps),
                "dt_max": max(x["dt"] for x in steps),
                "peak_rss_bytes": m["peak_rss_bytes"],
                "other_load_cores": m["other_load_cores"],
                "command": "OMP_NUM_THREADS=%d build/isph run cases/dam_break_classic.yaml" % threads,
                "run_dir": os.path.relpath(out, ROOT),
            }
            log(f"  {r['process_wall_seconds']:.1f} s wall ({r['loop_wall_seconds']:.1f} s in the time loop), "
                f"{r['steps']} steps, other load {r['other_load_cores']:.2f} cores")
            results.append(r)
        classic = {"started": self.started, "finished": now(), "command": " ".join(["tools/bench"] + sys.argv[1:]),
                   "machine": machine_info(), "build": build_info(self.isph), "runs": results}
        write_json(os.path.join(self.work, "classic.json"), classic)


def size_record(a, target, threads, extra_petsc, dx, dt, run_a, run_b):
    """The bench.json record of one size (docs/benchmarks.md, "bench.json") from its warm-up run A and its
    measured run B: B's measured steps, and B minus A for the cumulative counters."""
    sa, sb = run_a["summary"], run_b["summary"]
    n_fluid = sb["n_particles"]["fluid"]
    n_particles = n_fluid + sb["n_particles"]["wall"]
    measured = run_b["log"][a.warmup:]
    step_seconds = [r["step_seconds"] for r in measured]
    total = sum(step_seconds)
    stages = {s: (sb["stage_seconds"].get(s, 0.0) - sa["stage_seconds"].get(s, 0.0)) / a.steps / n_particles
              for s in STAGES}
    # The PPE's rows are the fluid particles and the wet walls, so their number moves with the water: the floor
    # gets their mean over run A's solves (-ppe_ksp_view_mat prints every solve's); nnz per row is the last solve's.
    mat_info = run_a["mat_info"] or [(n_fluid, 0)]
    rows, nnz = mat_info[-1]
    # PETSc events of the measured steps (B - A), per step
    events = {}
    for ev, (cnt_b, t_b) in run_b["log_view"].items():
        cnt_a, t_a = run_a["log_view"].get(ev, (0, 0.0))
        events[ev] = {"count": cnt_b - cnt_a, "seconds_per_step": (t_b - t_a) / a.steps}
    rec = {
        "n_particles": n_particles,
        "steps": a.steps,
        "seconds_per_particle_step": total / a.steps / n_particles,
        "stage_seconds_per_particle_step": stages,
        "ppe_iterations_mean": sum(r["ksp_iterations"] for r in measured) / len(measured),
        "ppe_nnz_per_row": nnz / rows if rows else None,
        "peak_rss_bytes": run_b["peak_rss_bytes"],
        "floor_seconds_per_unknown": None,
        "floor_iterations": None,
        # extensions
        "dimension": sb.get("dimension", 2),
        "target": target,
        "particle_spacing": dx,
        "n_fluid": n_fluid,
        "n_wall": sb["n_particles"]["wall"],
        "ppe_unknowns": rows,
        "ppe_unknowns_mean": sum(r for r, _ in mat_info) / len(mat_info),
        "dt": dt,
        "warmup_steps": a.warmup,
        "omp_threads": threads,
        "petsc_options": list(extra_petsc),
        "seconds_per_step": total / a.steps,
        "seconds_per_step_median": sorted(step_seconds)[len(step_seconds) // 2],
        "seconds_per_fluid_particle_step": total / a.steps / n_fluid,
        "stage_sum_seconds_per_particle_step": sum(stages.values()),
        "ppe_iterations_max": max(int(r["ksp_iterations"]) for r in measured),
        "ppe_iterations_warmup": [int(r["ksp_iterations"]) for r in run_b["log"][:a.warmup]],
        "n_surface_mean": sum(r["n_surface"] for r in measured) / len(measured),
        "sim_time_window": [run_b["log"][a.warmup - 1]["time"] if a.warmup else 0.0, run_b["log"][-1]["time"]],
        "peak_rss_bytes_per_particle": run_b["peak_rss_bytes"] / n_particles,
        "petsc_events_seconds_per_step": {k: v for k, v in events.items()
                                          if k in ("KSPSolve", "KSPSetUp", "PCSetUp", "PCApply", "MatMult",
                                                   "MatAssemblyBegin", "MatAssemblyEnd", "MatConvert")},
        "wall_seconds_runs": [run_a["wall_seconds"], run_b["wall_seconds"]],
        "other_load_cores": run_b["other_load_cores"],
        "run_dirs": [os.path.relpath(run_a["dir"], ROOT), os.path.relpath(run_b["dir"], ROOT)],
    }
    return rec


def strip(rec):
    keep = ("n_particles", "omp_threads", "seconds_per_particle_step", "stage_seconds_per_particle_step",
            "ppe_iterations_mean", "seconds_per_step", "other_load_cores")
    return {k: rec[k] for k in keep}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true",
                      help="only the two smallest sizes, the 3D dam break at 0.04 m only, no classic run")
    mode.add_argument("--classic", action="store_true", help="only the classic dam break (time to solution)")
    mode.add_argument("--report", action="store_true", help="only regenerate docs/benchmarks.md and the plots")
    mode.add_argument("--parallel", action="store_true",
                      help="only the MPI runs: strong and weak scaling, the classic dam break on 2 ranks")
    mode.add_argument("--only-3d", action="store_true",
                      help="only the 3D part of the size sweep (the 3D dam break at --spacings-3d and its floor)")
    p.add_argument("--no-3d", action="store_true", help="leave the 3D part out of the size sweep")
    p.add_argument("--spacings-3d", default=None,
                   help="particle spacings (m) of the 3D part, comma-separated (default 0.04,0.02; --quick: 0.04)")
    p.add_argument("--parallel-size", type=int, default=640_000, help="size of the strong-scaling runs (640000)")
    p.add_argument("--parallel-ranks", default="1,2", help="rank counts of the parallel runs (default 1,2)")
    p.add_argument("--no-parallel-classic", action="store_true", help="leave the classic run out of --parallel")
    p.add_argument("--no-parallel-3d", action="store_true", help="leave the 3D dam break out of --parallel")
    p.add_argument("--repeat", type=int, default=3,
                   help="rounds of the strong, weak and 3D runs of --parallel, alternating their order; the fastest "
                        "round of each is reported (default 3)")
    p.add_argument("--sizes", help="comma-separated target particle counts (default 10000,40000,160000,640000)")
    p.add_argument("--no-big", dest="big", action="store_false", help="do not add the 1M size in a full run")
    p.add_argument("--warmup", type=int, default=5, help="warm-up steps W (default 5)")
    p.add_argument("--steps", type=int, default=20, help="measured steps S (default 20)")
    p.add_argument("--threads-size", type=int, default=None,
                   help="size of the 1 vs 2 threads comparison (default 160000 in a full run, 0 = none)")
    p.add_argument("--classic-threads", default="1,2", help="thread counts of the classic run (default 1,2)")
    p.add_argument("--no-classic", action="store_true", help="leave the classic run out of a full run")
    p.add_argument("--floor-repeat", type=int, default=3,
                   help="at least this many floor solves per size, and at least 2 s of them; the fastest counts (3)")
    p.add_argument("--petsc", default="", help="extra PETSc options for isph, e.g. '-ppe_pc_hypre_boomeramg_...'")
    p.add_argument("--set", dest="isph_set", action="append", default=[], metavar="KEY=VALUE",
                   help="extra --set for the dam-break runs of the size sweep (experiments; repeatable)")
    p.add_argument("--floor-options", default="", help="extra PETSc options for bench_floor")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "bench"), help="work directory (out/bench)")
    p.add_argument("--no-build", action="store_true", help="use build/isph as it is, do not run the build")
    p.add_argument("--no-doc", action="store_true", help="do not regenerate docs/benchmarks.md and the plots")
    a = p.parse_args()
    a.custom = a.sizes is not None or bool(a.isph_set) or bool(a.petsc)
    a.sizes = [int(s) for s in a.sizes.split(",")] if a.sizes else (FULL_SIZES[:2] if a.quick else FULL_SIZES)
    if a.quick or a.custom:
        a.big = False
    if a.threads_size is None:
        a.threads_size = 0 if (a.quick or a.custom) else 160_000
    a.classic_threads = [int(t) for t in a.classic_threads.split(",") if t]
    a.parallel_ranks = [int(r) for r in a.parallel_ranks.split(",") if r]
    a.petsc = a.petsc.split()
    a.custom = a.custom or bool(a.petsc)
    a.floor_options = a.floor_options.split()
    a.spacings_3d = ([float(x) for x in a.spacings_3d.split(",") if x] if a.spacings_3d else
                     list(SPACINGS_3D[:1] if a.quick else SPACINGS_3D))
    if a.only_3d and a.no_3d:
        p.error("--only-3d and --no-3d exclude each other")
    if a.warmup < 1 or a.steps < 1 or a.repeat < 1:
        p.error("--warmup, --steps and --repeat must be at least 1")
    return a


def main():
    a = parse_args()
    bench = Bench(a)
    bench.started = now()
    if not a.report:
        bench.prepare_binaries()
        if a.classic:
            bench.classic()
        elif a.parallel:
            parallel.run(bench)
        else:
            if not a.only_3d:
                bench.sweep()
            if not a.no_3d:
                bench.sweep_3d()
            if not (a.quick or a.custom or a.no_classic or a.only_3d):
                bench.classic()
    if not a.no_doc:
        report.render(bench.work, ROOT)
        log("wrote docs/benchmarks.md and docs/images/benchmarks/")

