"""tools/bench --parallel: isph on several MPI ranks (docs/benchmarks.md, "Parallel runs"; docs/parallel.md).

  strong scaling  the scaled dam break at --parallel-size particles (640k) on each of --parallel-ranks (1, 2): the
                  same warm-up subtraction as the size sweep (run A: W steps, run B: W + S steps, one MPI process
                  per rank, one OpenMP thread each); per step: wall seconds (rank 0's log.csv step_seconds, every
                  rank takes part in the collectives of a step), each stage's seconds on every rank
                  (summary.json stage_seconds_per_rank, B - A), ghosts received from other ranks (halo volume),
                  the load imbalance at the migrations
  weak scaling    half the size on 1 rank against the full size on 2 (the same particles per rank)
  3D              cases/dam_break_3d.yaml at dx = 20 mm (about 200k particles), the same way, on every R: the
                  per-particle cost and halo volume in 3D that docs/parallel.md projects to 1e8 particles
  classic         cases/dam_break_classic.yaml to t = 1 s, the whole `mpirun -np R isph run` process, for every R
  ceiling         R independent 1-rank copies of the strong-scaling run at once, for every R > 1: how much slower
                  each copy steps when R processes share the machine (memory bandwidth and caches; no communication
                  at all), so R x (1-rank seconds per step) / (a copy's seconds per step) is the most R ranks can
                  gain here over one, whatever the code does

Writes WORK/parallel.json; docs/benchmarks.md renders it (report.py).
"""
import datetime
import os
import sys
from concurrent.futures import ThreadPoolExecutor

from validation import isph_io

from . import ROOT, STAGES
from .dam_break import CASE_3D, CLASSIC_CASE, FRONT_SPEED, FRONT_SPEED_3D, fixed_dt, spacing_for
from .machine import build_info, machine_info, now, write_json
from .measure import run_measured


def log(msg):
    print(f"[bench {datetime.datetime.now():%H:%M:%S}] {msg}", flush=True)


def per_rank_stage_seconds(run_a, run_b, steps):
    """{stage: [seconds per step on each rank]} of the measured steps (B - A)."""
    a = run_a["summary"]["stage_seconds_per_rank"]
    b = run_b["summary"]["stage_seconds_per_rank"]
    return {s: [(tb - ta) / steps for ta, tb in zip(a.get(s, []), b.get(s, []))] for s in STAGES if s in b}


def measure(bench, target, ranks, case=None, dx=None, dt=None, tag=None):
    """One configuration: the scaled 2D dam break at ~target particles, or `case` at spacing dx and step dt."""
    a = bench.args
    if case is None:
        dx = spacing_for(target)
        dt = fixed_dt(dx, FRONT_SPEED)
        tag = f"mpi_n{target}_r{ranks}"
    if getattr(bench, "round", 0) > 0:
        tag += f"_round{bench.round}"
    log(f"{tag}: {ranks} rank(s), dx = {dx:.6g} m, dt = {dt:.4g} s: warm-up run ({a.warmup} steps)")
    extra = {} if case is None else {"case": case}
    run_a = bench.isph_run(tag + "_warm", dx, dt, a.warmup, 1, list(a.petsc), ranks=ranks, **extra)
    log(f"  measured run ({a.warmup} + {a.steps} steps)")
    run_b = bench.isph_run(tag + "_meas", dx, dt, a.warmup + a.steps, 1, list(a.petsc), ranks=ranks, **extra)
    sb = run_b["summary"]
    n = sb["n_particles"]["fluid"] + sb["n_particles"]["wall"]
    measured = run_b["log"][a.warmup:]
    seconds = sum(r["step_seconds"] for r in measured) / a.steps
    stages = per_rank_stage_seconds(run_a, run_b, a.steps)
    part = sb["partition"]
    rec = {
        "case": os.path.relpath(case, ROOT) if case else "cases/dam_break.yaml",
        "target": target,
        "ranks": ranks,
        "n_particles": n,
        "n_fluid": sb["n_particles"]["fluid"],
        "particle_spacing": dx,
        "dt": dt,
        "warmup_steps": a.warmup,
        "steps": a.steps,
        "seconds_per_step": seconds,
        "seconds_per_particle_step": seconds / n,
        "stage_seconds_per_step_per_rank": stages,
        "ppe_iterations_mean": sum(r["ksp_iterations"] for r in measured) / len(measured),
        "ghosts_per_step": part["ghosts_per_step"],
        "ghosts_per_step_per_rank": part["ghosts_per_step_per_rank"],
        "imbalance_mean": part["imbalance_mean"],
        "imbalance_max": part["imbalance_max"],
        "rebalances": part["rebalances"],
        "owned_at_end": part["owned_at_end"],
        "peak_rss_bytes_largest_rank": run_b["peak_rss_bytes"],
        "other_load_cores": run_b["other_load_cores"],
        "loadavg": os.getloadavg(),
        "run_dirs": [os.path.relpath(run_a["dir"], ROOT), os.path.relpath(run_b["dir"], ROOT)],
    }
    log(f"  {seconds:.3f} s/step, {rec['seconds_per_particle_step'] * 1e6:.2f} us/particle-step, "
        f"{rec['ghosts_per_step']:.0f} ghosts/step, imbalance {rec['imbalance_mean']:.3f}, "
        f"other load {rec['other_load_cores']:.2f} cores")
    return rec


def classic(bench, ranks):
    out = os.path.join(bench.runs, f"classic_r{ranks}")
    os.makedirs(out, exist_ok=True)
    cmd = bench.mpi_prefix(ranks) + [bench.isph, "run", CLASSIC_CASE, "--out", out] + bench.args.petsc
    log(f"classic dam break (0.01 m, t = 1 s) on {ranks} rank(s)")
    m = run_measured(cmd, bench.env(1), os.path.join(out, "stdout.txt"), os.path.join(out, "stderr.txt"))
    if m["returncode"] != 0:
        sys.exit(f"tools/bench: the classic dam break on {ranks} ranks failed (status {m['returncode']}) in {out}")
    s = isph_io.summary(out)
    steps = isph_io.log_rows(out)
    r = {
        "ranks": ranks,
        "omp_threads": 1,
        "process_wall_seconds": m["wall_seconds"],
        "loop_wall_seconds": s["wall_seconds"],
        "steps": s["steps"],
        "n_fluid": s["n_particles"]["fluid"],
        "n_wall": s["n_particles"]["wall"],
        "ppe_iterations_mean": s["ksp_iterations"]["mean"],
        "ppe_iterations_max": s["ksp_iterations"]["max"],
        "stage_seconds": s["stage_seconds"],
        "stage_seconds_per_rank": s.get("stage_seconds_per_rank", {}),
        "partition": s.get("partition", {}),
        "dt_min": min(x["dt"] for x in steps),
        "dt_max": max(x["dt"] for x in steps),
        "peak_rss_bytes_largest_rank": m["peak_rss_bytes"],
        "other_load_cores": m["other_load_cores"],
        "loadavg": os.getloadavg(),
        "command": (f"mpirun -np {ranks} " if ranks > 1 else "") + "build/isph run cases/dam_break_classic.yaml",
        "run_dir": os.path.relpath(out, ROOT),
    }
    log(f"  {r['process_wall_seconds']:.1f} s wall ({r['loop_wall_seconds']:.1f} s in the time loop), "
        f"{r['steps']} steps, other load {r['other_load_cores']:.2f} cores")
    return r


def ceiling(bench, target, copies, alone):
    """`copies` independent 1-rank runs of the strong-scaling configuration at once (no MPI between them);
    `alone` is the 1-rank strong-scaling record, measured by itself."""
    a = bench.args
    dx = spacing_for(target)
    dt = fixed_dt(dx, FRONT_SPEED)
    log(f"ceiling: {copies} independent 1-rank copies at once, {target} particles, {a.warmup + a.steps} steps each")
    with ThreadPoolExecutor(copies) as pool:
        runs = list(pool.map(lambda c: bench.isph_run(f"ceiling_n{target}_x{copies}_{c}", dx, dt, a.warmup + a.steps,
                                                      1, list(a.petsc)), range(copies)))
    each = [sum(r["step_seconds"] for r in run["log"][a.warmup:]) / a.steps for run in runs]
    mean = sum(each) / len(each)
    rec = {"copies": copies, "target": target, "seconds_per_step_each": each,
           "seconds_per_step_alone": alone["seconds_per_step"],
           "seconds_per_step_alone_rounds": alone.get("seconds_per_step_rounds", [alone["seconds_per_step"]]),
           "slowdown": mean / alone["seconds_per_step"],
           "ceiling_speedup": copies * alone["seconds_per_step"] / mean,
           "run_dirs": [os.path.relpath(run["dir"], ROOT) for run in runs]}
    log(f"  {' / '.join(f'{s:.3f}' for s in each)} s per step each against {alone['seconds_per_step']:.3f} alone: "
        f"ceiling {rec['ceiling_speedup']:.2f} x on {copies} ranks")
    return rec


def best_of_rounds(bench, configs):
    """Measure every configuration (a list of (key, thunk)) in --repeat rounds, each round in the reverse order of
    the last, and keep for each the record of its fastest round, with every round's seconds per step in
    `seconds_per_step_rounds`. This VM's speed drifts by up to a third over minutes (docs/benchmarks.md, Method):
    alternating the order spreads a slow spell over all configurations, and the fastest round of each is the one
    least disturbed by it, so ratios of the minima compare the code, not the moment."""
    a = bench.args
    records = {key: [] for key, _ in configs}
    order = list(configs)
    for k in range(a.repeat):
        bench.round = k
        if a.repeat > 1:
            log(f"round {k + 1} of {a.repeat}")
        for key, thunk in order:
            records[key].append(thunk())
        order.reverse()
    bench.round = 0
    best = {}
    for key, recs in records.items():
        rec = dict(min(recs, key=lambda r: r["seconds_per_step"]))
        rec["seconds_per_step_rounds"] = [r["seconds_per_step"] for r in recs]
        best[key] = rec
    return best


def run(bench):
    a = bench.args
    started = now()
    load_before = os.getloadavg()
    r_max = max(a.parallel_ranks)
    configs = [(("strong", r), lambda r=r: measure(bench, a.parallel_size, r)) for r in a.parallel_ranks]
    # Weak scaling: the same number of particles per rank; 1 rank at size / R_max.
    if r_max > 1:
        configs.append((("weak", 1), lambda: measure(bench, a.parallel_size // r_max, 1)))
    # 3D, for the projection to 1e8 particles (docs/parallel.md): the 3D dam break at dx = 20 mm (~200k particles),
    # dt from the same front-speed rule with the column's height 0.55 m.
    if not a.no_parallel_3d:
        dx3 = 0.02
        dt3 = fixed_dt(dx3, FRONT_SPEED_3D)
        configs += [(("3d", r), lambda r=r: measure(bench, None, r, case=CASE_3D, dx=dx3, dt=dt3, tag=f"mpi_3d_r{r}"))
                    for r in a.parallel_ranks]
    best = best_of_rounds(bench, configs)
    strong = [best[("strong", r)] for r in a.parallel_ranks]
    weak = [best[("weak", 1)], best[("strong", r_max)]] if r_max > 1 else []
    three_d = [best[("3d", r)] for r in a.parallel_ranks] if not a.no_parallel_3d else []
    classics = [] if a.no_parallel_classic else [classic(bench, r) for r in a.parallel_ranks]
    alone = next((s for s in strong if s["ranks"] == 1), None)
    ceilings = [ceiling(bench, a.parallel_size, r, alone) for r in a.parallel_ranks if r > 1 and alone]
    result = {
        "started": started,
        "finished": now(),
        "command": " ".join(["tools/bench"] + sys.argv[1:]),
        "repeat": a.repeat,
        "loadavg_before": load_before,
        "loadavg_after": os.getloadavg(),
        "machine": machine_info(),
        "build": build_info(bench.isph),
        "petsc_options": a.petsc,
        "strong": strong,
        "weak": weak,
        "three_d": three_d,
        "classic": classics,
        "ceiling": ceilings,
    }
    write_json(os.path.join(bench.work, "parallel.json"), result)
    log(f"wrote {os.path.join(bench.work, 'parallel.json')}")
