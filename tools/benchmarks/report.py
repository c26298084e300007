"""docs/benchmarks.md and docs/images/benchmarks/*.png from the JSON files tools/bench and tools/bench_levers
write: one function per section of the page.

    /usr/bin/python3 tools/bench_report.py [WORK_DIR]     (default out/bench; `tools/bench --report` does the same)

Every number in docs/benchmarks.md comes from WORK_DIR/bench.json, bench_run.json, bench_3d.json, classic.json,
parallel.json, levers.json and levers_3d.json; the file is overwritten, so edit this module, not the Markdown.
"""
import json
import os
import shutil

from report_helpers import pyplot, save, status, write_text

from . import ROOT, STAGES

# A run counts as taken "under load" when other processes used more than this many cores on average meanwhile.
LOAD_LIMIT = 0.15
# The MPI targets of the parallel issue: strong-scaling speed-up 1 -> 2 ranks at 640k particles, and peak memory.
STRONG_TARGET = 1.7
MEMORY_TARGET_BYTES = 1536
# Quoted in the issue, not measured here.
DUALSPHYSICS_SECONDS = 321.0
PYSPH_SECONDS = 165.0
CLASSIC_TARGET_SECONDS = 160.0


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def us(x):
    return "" if x is None else f"{x * 1e6:.3g}"


def fmt_n(n):
    return f"{n:,}".replace(",", " ")


def ms(x):
    return "" if x is None else f"{x * 1e3:.3g}"


# ---------------------------------------------------------------------------------------------------------------
# Plots


def plot_cost(plt, recs, image_dir):
    """Cost per particle-step of the full step and of every stage against N, with the floor."""
    n = [r["n_particles"] for r in recs]
    fig, ax = plt.subplots(figsize=(9.5, 5.2))
    markers = "os^vD<>p"
    for k, s in enumerate(STAGES):
        if not all(r["stage_seconds_per_particle_step"].get(s) for r in recs):
            continue  # not measured (older records) or 0 (shifting off): nothing to draw on a log scale
        y = [r["stage_seconds_per_particle_step"][s] * 1e6 for r in recs]
        ax.loglog(n, y, marker=markers[k % len(markers)], ms=4, lw=1, label=s)
    ax.loglog(n, [r["seconds_per_particle_step"] * 1e6 for r in recs], "k-o", lw=2.2, label="full step")
    fl = [(r["n_particles"], r["floor_seconds_per_unknown"] * 1e6) for r in recs if r.get("floor_seconds_per_unknown")]
    if fl:
        ax.loglog([a for a, _ in fl], [b for _, b in fl], "k--s", lw=1.6, ms=4,
                  label="floor: CG+BoomerAMG, 5-point (per unknown)")
        ax.loglog([a for a, _ in fl], [3 * b for _, b in fl], "k:", lw=1.2, label="3 x floor (target)")
    ax.set_xlabel("particles N (fluid + wall)")
    ax.set_ylabel("wall seconds per particle-step [us]")
    ax.set_title("isph 2D dam break: cost per particle and step, %d thread%s" %
                 (recs[0]["omp_threads"], "" if recs[0]["omp_threads"] == 1 else "s"))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    save(fig, os.path.join(image_dir, "cost_per_particle_step.png"), dpi=110, bbox_inches=None)


def plot_iterations_memory(plt, recs, image_dir):
    """PPE iterations and bytes per particle against N."""
    n = [r["n_particles"] for r in recs]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.semilogx(n, [r["ppe_iterations_mean"] for r in recs], "o-", label="isph PPE (mean, CG+BoomerAMG)")
    a1.semilogx([r["n_particles"] for r in recs if r.get("floor_iterations") is not None],
                [r["floor_iterations"] for r in recs if r.get("floor_iterations") is not None], "s--",
                label="floor (5-point, zero guess)")
    a1.axhline(1.3 * recs[0]["ppe_iterations_mean"], color="grey", ls=":", label="1.3 x PPE at smallest N")
    a1.set_xlabel("particles N")
    a1.set_ylabel("iterations per solve")
    a1.set_ylim(bottom=0)
    a1.grid(True, which="both", alpha=0.3)
    a1.legend(fontsize=8)
    a2.semilogx(n, [r["peak_rss_bytes"] / r["n_particles"] for r in recs], "o-", label="peak RSS / N")
    if len(recs) >= 2:
        slope = [(recs[i]["peak_rss_bytes"] - recs[i - 1]["peak_rss_bytes"]) /
                 (recs[i]["n_particles"] - recs[i - 1]["n_particles"]) for i in range(1, len(recs))]
        a2.semilogx(n[1:], slope, "^--", label="incremental: dRSS / dN")
    a2.axhline(1536, color="grey", ls=":", label="1.5 KB target")
    a2.set_yscale("log")
    a2.set_xlabel("particles N")
    a2.set_ylabel("bytes per particle")
    a2.grid(True, which="both", alpha=0.3)
    a2.legend(fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(image_dir, "iterations_memory.png"), dpi=110, bbox_inches=None)


def plot(records, image_dir):
    plt = pyplot()
    recs = sorted(records, key=lambda r: r["n_particles"])
    plot_cost(plt, recs, image_dir)
    plot_iterations_memory(plt, recs, image_dir)


# ---------------------------------------------------------------------------------------------------------------
# Levers (tools/bench_levers, levers.json)


def matmult_seconds(r):
    return r["matmult_seconds"] / max(r["matmult_count"], 1)


def setup_units(r):
    return r["pcsetup_seconds"] / max(r["amg_setups"], 1) / matmult_seconds(r)


def solve_units(r):
    return (r["pcsetup_seconds"] + r["kspsolve_seconds"]) / matmult_seconds(r) / max(r["steps"], 1)


def whole_run(r, base):
    if not base:
        return "-"
    return f"{solve_units(r) * r['steps'] / (solve_units(base) * base['steps']):.2f} x"


def render_levers(w, levers):
    """The lever table of one lever set (levers.json, levers_3d.json): prediction first, then the measured
    outcome. Files written before the sets had a header of their own are the 2D set."""
    recs = levers["records"]
    base = next((r for r in recs if r["name"] == "default" and r["returncode"] == 0), None)
    command = levers.get("command", "tools/bench_levers")
    twin = levers.get("noise_twin", "coo")
    n = next((r["n_particles"] for r in recs if r.get("n_particles")), 10_368)
    case_args = " ".join(levers.get("case_args", []))
    w(f"`{command}` runs `{levers['case']}`{f' with `{case_args}`' if case_args else ''} ({fmt_n(n)} particles) "
      f"to t = {levers['end_time']} s once per lever,")
    w("one thread, frames off. Steps, PPE iterations and BoomerAMG setups do not depend on the machine's load; *CPU*")
    w("is the process's user + system time, which depends on it less than wall time does (*other load*, in cores, is")
    w("what other processes used meanwhile). Each")
    w(f"prediction was written in `{command}` before the lever was first measured.")
    w("")
    w("*Solve per step* is (PCSetUp + KSPSolve) / steps in units of the same run's cost of one product with the")
    w("PPE matrix (the PETSc `MatMult` event: time / count). The unit is the same computation in every lever, and a")
    w("ratio of two times from one run hardly depends on the load, so this column is what the levers are judged by;")
    w(f"*one setup* is a BoomerAMG setup in the same unit. The `{twin}` lever does exactly the solver work of "
      "`default`,")
    w("so the difference between those two rows is the measurement's noise.")
    w("")
    w("*Solve, whole run* multiplies by the steps, for levers that change the step count (the time step).")
    w("")
    w("| lever | steps | PPE iterations (mean) | AMG setups | one setup (MatMults) | solve per step (MatMults) | vs default | solve, whole run, vs default | PCSetUp (s) | KSPSolve (s) | CPU (s) | other load |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in recs:
        if r["returncode"] != 0:
            w(f"| `{r['name']}` | failed (status {r['returncode']}) | | | | | | | | | {r['cpu_seconds']:.1f} | "
              f"{r['other_load_cores']:.2f} |")
            continue
        w(f"| `{r['name']}` | {r['steps']} | {r['ppe_iterations_mean']:.2f} | {r['amg_setups']} | "
          f"{setup_units(r):.0f} | {solve_units(r):.0f} | "
          f"{f'{solve_units(r) / solve_units(base):.2f} x' if base else '-'} | "
          f"{whole_run(r, base)} | "
          f"{r['pcsetup_seconds']:.1f} | {r['kspsolve_seconds']:.1f} | {r['cpu_seconds']:.1f} | "
          f"{r['other_load_cores']:.2f} |")
    w("")
    checked = [r for r in recs if r.get("validation")]
    if checked:
        w("Levers that change accuracy, checked against the fast validation tests (`ctest -L validation` with the")
        w("lever's options in `PETSC_OPTIONS`):")
        w("")
        for r in checked:
            v = r["validation"]
            verdict_text = ("every test passed: can be taken" if not v["failed"] else
                            "failed " + ", ".join(f"`{t}`" for t in v["failed"]) + ": not taken")
            w(f"- `{r['name']}`: {v['summary']}; {verdict_text}.")
        w("")
    _machine_lines(w, levers["machine"], levers["build"])
    w("")
    w("Predictions, arguments and decisions:")
    w("")
    for r in recs:
        w(f"- `{r['name']}` ({' '.join(r['args']) or 'no extra arguments'}): *predicted:* {r['prediction']}"
          + (f" *Decision:* {r['decision']}" if r.get("decision") else ""))
    w("")


# ---------------------------------------------------------------------------------------------------------------
# The page, one function per section; each appends its lines with w


def _title(w, records, classic, three_d):
    """Title, the generated-file note and, when runs were taken under load, the provisional banner."""
    w("# Benchmarks")
    w("")
    w("<!-- Generated by tools/bench (tools/benchmarks/report.py) from out/bench/*.json; do not edit by hand: edit")
    w("     tools/benchmarks/report.py and run `tools/bench --report`. -->")
    w("")
    w("This page is written by `tools/bench`. Every number on it is that script's output, copied from the JSON files")
    w("it writes (`out/bench/bench.json`, `bench_run.json`, `bench_3d.json`, `classic.json`; copies in")
    w("`docs/images/benchmarks/`).")
    w("")
    busy = []
    for recs in (records, three_d["records"] if three_d else None):
        busy += [r for r in recs or [] if r.get("other_load_cores", 0) > LOAD_LIMIT]
    if classic:
        busy += [r for r in classic["runs"] if r.get("other_load_cores", 0) > LOAD_LIMIT]
    if busy:
        w("> **Provisional numbers.** Some runs below were taken while other jobs used the machine (column *other load*:")
        w(f"> the average number of cores other processes kept busy during the run; above {LOAD_LIMIT} the run is")
        w("> marked with †). On a 2-core machine that slows isph down and makes every timing here an upper bound.")
        w("> Rerun `tools/bench` on a quiet machine to replace them; the command regenerates this whole page.")
        w("")


def _how_to_run(w):
    w("## Contents")
    w("")
    w("- [How to run](#how-to-run)")
    w("- [Runs on this page](#runs-on-this-page)")
    w("- [Cost per particle and step](#cost-per-particle-and-step)")
    w("  - [3D](#3d)")
    w("- [Targets](#targets)")
    w("- [Where the time goes](#where-the-time-goes)")
    w("- [One or two threads](#one-or-two-threads)")
    w("- [Time to solution: the classic dam break](#time-to-solution-the-classic-dam-break)")
    w("- [Parallel runs (MPI)](#parallel-runs-mpi)")
    w("- [Method](#method)")
    w("- [Levers](#levers)")
    w("  - [3D BoomerAMG settings](#3d-boomeramg-settings)")
    w("")
    w("## How to run")
    w("")
    w("```sh")
    w("tools/bench            # everything (~35 min on a quiet 2-core machine): sizes 10k..640k (+1M if memory allows),")
    w("                       # 1 vs 2 threads at 160k, the 3D dam break at 43k and 205k particles, the classic dam")
    w("                       # break with 1 and 2 threads; rewrites this page")
    w("tools/bench --quick    # the two smallest sizes and the 3D one at 43k only, no classic run (a few minutes):")
    w("                       # tests the pipeline")
    w("tools/bench --only-3d  # only the 3D part of the size sweep (~3 min); --no-3d leaves it out of the others")
    w("tools/bench --classic  # only the classic dam break (time to solution)")
    w("tools/bench --parallel # only the MPI runs: strong and weak scaling 1 -> 2 ranks at 640k particles, the classic")
    w("                       # dam break on 1 and 2 ranks (tools/benchmarks/parallel.py)")
    w("tools/bench --report   # only re-render this page and the plots from out/bench/*.json")
    w("tools/bench --help     # options: --sizes, --spacings-3d, --warmup, --steps, --petsc '-ppe_...', --set key=value,")
    w("                       # --out, --no-build, --no-doc")
    w("tools/bench_levers     # the speed levers of the 2D dam break, one run each (~15 min): section Levers")
    w("tools/bench_levers --3d  # the BoomerAMG settings on the 3D dam break (~15 CPU min): its 3D subsection")
    w("```")
    w("")
    w("`tools/bench` builds `isph` and `bench_floor` (`cmake --build build --target isph bench_floor`), copies both")
    w("binaries to `out/bench/bin/` so that a rebuild during the run cannot change what is measured, and runs")
    w("everything from there. Use `--out DIR --no-doc` for experiments that should not replace this page.")
    w("")


def _machine_lines(w, m, b):
    w(f"- Machine: {m['cpu']}, {m['cores']} cores, {m['memory_bytes'] / 2**30:.1f} GiB, {m['os']}, "
      f"Linux {m['kernel']}.")
    w(f"- Build: {b['isph_version'] or 'isph ?'} ({b['build_type'] or '?'}), git {b['git_describe'] or '?'}"
      + (f" with uncommitted changes in {len(b['modified_sources'])} files of src/ and solvers/"
         if b.get("modified_sources") else "")
      + f"; {b['compiler']}; PETSc {b['petsc']}, hypre {b['hypre'] or '?'}.")


def _runs_on_page(w, run, classic, three_d):
    w("## Runs on this page")
    w("")
    if run:
        w(f"**Size sweep** (`bench.json`): `{run['command']}` ({run['kind']} run), {run['started']} to "
          f"{run['finished']}, {run['elapsed_seconds'] / 60:.1f} min; load average "
          f"{run['loadavg_before'][0]:.2f} before, {run['loadavg_after'][0]:.2f} after.")
        w("")
        _machine_lines(w, run["machine"], run["build"])
        w("")
    if three_d:
        w(f"**3D part of the size sweep** (`bench_3d.json`): `{three_d['command']}`, {three_d['started']} to "
          f"{three_d['finished']}; machine and build in [3D](#3d).")
        w("")
    if classic:
        w(f"**Classic dam break** (`classic.json`): `{classic['command']}`, {classic['started']} to "
          f"{classic['finished']}.")
        w("")
        if not run or classic["build"]["isph_sha256"] != run["build"]["isph_sha256"]:
            _machine_lines(w, classic["machine"], classic["build"])
            w("")
            if run:
                w("The classic run used a different isph binary from the size sweep (see the build lines).")
                w("")
    if run and run["kind"] == "quick":
        w("The size sweep on this page is a `--quick` run (two sizes): it tests the pipeline; the targets at 160k and")
        w("640k particles need the full run.")
        w("")


def step_over_floor(r):
    """The P1-style ratio: the full step per particle over the floor per unknown (None without a floor)."""
    return r["seconds_per_particle_step"] / r["floor_seconds_per_unknown"] if r.get("floor_seconds_per_unknown") else None


def ppe_unknowns(r):
    """The PPE's unknowns the floor was given: the mean over run A's solves (older records: the last solve's)."""
    return round(r.get("ppe_unknowns_mean", r["ppe_unknowns"]))


def _stage_table(w, recs):
    """Microseconds per particle-step of the full step and of every stage, one row per size."""
    w("| N | dx (mm) | fluid | full step | " + " | ".join(STAGES) + " | other load |")
    w("|" + "---|" * (5 + len(STAGES)))
    for r in recs:
        st = r["stage_seconds_per_particle_step"]
        mark = " †" if r.get("other_load_cores", 0) > LOAD_LIMIT else ""
        w(f"| {fmt_n(r['n_particles'])} | {r['particle_spacing'] * 1e3:.4g} | {fmt_n(r['n_fluid'])} | "
          f"**{us(r['seconds_per_particle_step'])}** | " + " | ".join(us(st.get(s)) for s in STAGES) +
          f" | {r.get('other_load_cores', 0):.2f}{mark} |")
    w("")


def _ppe_table(w, recs, stencil):
    """Step, PPE, memory and floor of every size; `stencil` names the floor's Laplacian."""
    w("| N | s per step | PPE unknowns | PPE iterations (mean) | nnz per row | peak RSS (MiB) | "
      f"RSS per particle (B) | floor, {stencil} (us per unknown) | floor setup + solve (us) | floor iterations | "
      "step / floor |")
    w("|" + "---|" * 11)
    for r in recs:
        ratio = step_over_floor(r)
        w(f"| {fmt_n(r['n_particles'])} | {r['seconds_per_step']:.3g} | {fmt_n(ppe_unknowns(r))} | "
          f"{r['ppe_iterations_mean']:.2f} | {r['ppe_nnz_per_row']:.1f} | {r['peak_rss_bytes'] / 2**20:.0f} | "
          f"{r['peak_rss_bytes'] / r['n_particles']:.0f} | {us(r.get('floor_seconds_per_unknown'))} | "
          f"{us(r.get('floor_setup_seconds_per_unknown'))} + {us(r.get('floor_solve_seconds_per_unknown'))} | "
          f"{r.get('floor_iterations', '')} | {'' if ratio is None else f'{ratio:.1f}'} |")
    w("")
    w("*full step* is the mean of `log.csv` `step_seconds` over the measured steps; the stage columns come from")
    w("`summary.json` `stage_seconds` (their sum is within "
      + f"{max(abs(r['stage_sum_seconds_per_particle_step'] / r['seconds_per_particle_step'] - 1) for r in recs) * 100:.0f}"
      + " % of the full step here). *step / floor* is the full step per particle over the floor per unknown.")
    w("")


def _cost(w, recs):
    w("## Cost per particle and step")
    w("")
    w(f"2D dam break (`cases/dam_break.yaml` scaled by `particle_spacing`), {recs[0]['omp_threads']} OpenMP "
      f"thread, one MPI process, {recs[0]['warmup_steps']} warm-up steps then {recs[0]['steps']} measured "
      "steps at a fixed dt (see [Method](#method)). Times are wall-clock microseconds per particle and step, "
      "N = fluid + wall particles.")
    w("")
    _stage_table(w, recs)
    _ppe_table(w, recs, "5-point")
    w("![cost per particle-step against N](images/benchmarks/cost_per_particle_step.png)")
    w("")
    w("![PPE iterations and memory against N](images/benchmarks/iterations_memory.png)")
    w("")


def _three_d(w, three_d, run, records):
    """The 3D part of the size sweep (bench_3d.json): the 3D dam break against the 7-point floor, and beside the
    2D sizes."""
    w("### 3D")
    w("")
    if not three_d or not three_d.get("records"):
        w("Not measured yet: `tools/bench --only-3d` (a full `tools/bench` includes it).")
        w("")
        return
    recs = sorted(three_d["records"], key=lambda r: r["n_particles"])
    first, last = recs[0], recs[-1]
    w(f"`{first['case']}` (SPHERIC Test 2: a column 1.228 m x 1 m x 0.55 m released towards the obstacle) as the "
      "case file has it, at particle_spacing " + " and ".join(f"{r['particle_spacing']:g} m" for r in recs) +
      f", {first['omp_threads']} OpenMP thread, one MPI process, {first['warmup_steps']} warm-up steps then "
      f"{first['steps']} measured steps at a fixed dt = cfl h / U with U = 2 sqrt(g 0.55 m) = "
      f"{three_d['front_speed']:.2f} m/s, measured as the 2D sizes (see [Method](#method)). The floor is "
      "`bench_floor -dim 3`: the 7-point Laplacian with as many unknowns as the PPE's mean over the warm-up "
      "solves, with the 2D floor's solver (CG + BoomerAMG, hypre's defaults, zero initial guess).")
    w("")
    w(f"`{three_d['command']}`, {three_d['started']} to {three_d['finished']}, "
      f"{three_d['elapsed_seconds'] / 60:.1f} min; load average {three_d['loadavg_before'][0]:.2f} before, "
      f"{three_d['loadavg_after'][0]:.2f} after; "
      + ("in the same invocation as the 2D size sweep above, so the 2D and 3D step / floor ratios were measured "
         "under the same conditions." if run and run.get("invocation_started") == three_d["invocation_started"]
         else "not in the same invocation as the 2D size sweep above (whose dates are in [Runs on this page]"
              "(#runs-on-this-page)): compare the two ratios with that in mind."))
    w("")
    _machine_lines(w, three_d["machine"], three_d["build"])
    w("")
    _stage_table(w, recs)
    _ppe_table(w, recs, "7-point")
    w("Inside the `solve` stage, ms per step (as in [Where the time goes](#where-the-time-goes)):")
    w("")
    _solve_table(w, recs)
    facts = []
    if len(recs) >= 2:
        growth = last["ppe_iterations_mean"] / first["ppe_iterations_mean"]
        slope = (last["peak_rss_bytes"] - first["peak_rss_bytes"]) / (last["n_particles"] - first["n_particles"])
        facts.append(f"PPE iterations {first['ppe_iterations_mean']:.2f} at {fmt_n(first['n_particles'])} and "
                     f"{last['ppe_iterations_mean']:.2f} at {fmt_n(last['n_particles'])} particles "
                     f"({growth:.2f} x for {last['n_particles'] / first['n_particles']:.1f} x the particles; the "
                     f"floor's {first.get('floor_iterations')} and {last.get('floor_iterations')})")
        facts.append(f"memory {last['peak_rss_bytes'] / last['n_particles']:.0f} B per particle at "
                     f"{fmt_n(last['n_particles'])} particles and {slope:.0f} B per added particle between the "
                     "two sizes (the fixed cost of PETSc, MPI and HDF5 removed)")
    if records and step_over_floor(last):
        near = min(records, key=lambda r: abs(r["n_particles"] - last["n_particles"]))
        if step_over_floor(near):
            facts.append(f"step / floor {step_over_floor(last):.1f} at {fmt_n(last['n_particles'])} particles in 3D "
                         f"against {step_over_floor(near):.1f} at {fmt_n(near['n_particles'])} in 2D, with "
                         f"{last['ppe_nnz_per_row']:.1f} against {near['ppe_nnz_per_row']:.1f} nonzeros per PPE row")
    if facts:
        w("Measured: " + "; ".join(facts) + ".")
        w("")


def _targets(w, recs, run, classic):
    w("## Targets")
    w("")
    w("Measured by the benchmark, not timed tests.")
    w("")
    w("| target | measured | verdict |")
    w("|---|---|---|")
    small, large = recs[0], recs[-1]
    by_t = {r["target"]: r for r in recs}
    for t in (160_000, 640_000):
        r = by_t.get(t)
        if r and r.get("floor_seconds_per_unknown"):
            ratio = r["seconds_per_particle_step"] / r["floor_seconds_per_unknown"]
            ratio_f = r["seconds_per_fluid_particle_step"] / r["floor_seconds_per_unknown"]
            w(f"| full step per particle <= 3 x floor per unknown at {fmt_n(r['n_particles'])} particles | "
              f"{us(r['seconds_per_particle_step'])} us vs {us(r['floor_seconds_per_unknown'])} us: "
              f"{ratio:.1f} x ({ratio_f:.1f} x per fluid particle) | {status(ratio <= 3.0)} |")
        else:
            w(f"| full step per particle <= 3 x floor per unknown at {fmt_n(t)} particles | not run | - |")
    if len(recs) >= 2:
        ri = large["ppe_iterations_mean"] / small["ppe_iterations_mean"]
        w(f"| PPE iterations at the largest N <= 1.3 x those at the smallest | {large['ppe_iterations_mean']:.2f}"
          f" at {fmt_n(large['n_particles'])} vs {small['ppe_iterations_mean']:.2f} at "
          f"{fmt_n(small['n_particles'])}: {ri:.2f} x | {status(ri <= 1.3)} |")
        rc = large["seconds_per_particle_step"] / small["seconds_per_particle_step"]
        w(f"| cost per particle-step at the largest N <= 1.3 x that at the smallest | "
          f"{us(large['seconds_per_particle_step'])} us vs {us(small['seconds_per_particle_step'])} us: "
          f"{rc:.2f} x | {status(rc <= 1.3)} |")
    mem = large["peak_rss_bytes"] / large["n_particles"]
    slope = None
    if len(recs) >= 2:
        slope = ((large["peak_rss_bytes"] - recs[-2]["peak_rss_bytes"]) /
                 (large["n_particles"] - recs[-2]["n_particles"]))
    w(f"| peak memory <= 1.5 KB (1536 B) per particle | {mem:.0f} B per particle at "
      f"{fmt_n(large['n_particles'])} (peak RSS {large['peak_rss_bytes'] / 2**20:.0f} MiB)"
      + (f"; {slope:.0f} B per added particle between the two largest sizes" if slope else "")
      + f" | {status(mem <= 1536)} |")
    if classic:
        best = min(classic["runs"], key=lambda r: r["process_wall_seconds"])
        w(f"| classic dam break (0.01 m, t = 1 s) well under {CLASSIC_TARGET_SECONDS:.0f} s | "
          f"{best['process_wall_seconds']:.0f} s ({best['omp_threads']} thread(s)) | "
          f"{status(best['process_wall_seconds'] < CLASSIC_TARGET_SECONDS)} |")
    w("")
    if run and run["kind"] == "quick":
        w("With a `--quick` run, *largest N* is the second size (about 40k particles), not 640k.")
        w("")


def _solve_table(w, recs):
    """The PETSc events inside the solve stage, ms per step, one row per size."""
    w("| N | solve stage | matrix build | PCSetUp (AMG setup) | KSPSolve (Krylov) | of which PCApply | "
      "AMG setup share of solve | floor: setup share |")
    w("|---|---|---|---|---|---|---|---|")
    for r in recs:
        ev = r.get("petsc_events_seconds_per_step", {})
        solve = r["stage_seconds_per_particle_step"]["solve"] * r["n_particles"]
        pcs = ev.get("PCSetUp", {}).get("seconds_per_step")
        ksp = ev.get("KSPSolve", {}).get("seconds_per_step")
        pca = ev.get("PCApply", {}).get("seconds_per_step")
        build = solve - pcs - ksp if pcs is not None and ksp is not None else None
        fs = (r["floor_setup_seconds_per_unknown"] /
              (r["floor_setup_seconds_per_unknown"] + r["floor_solve_seconds_per_unknown"])
              if r.get("floor_seconds_per_unknown") else None)
        w(f"| {fmt_n(r['n_particles'])} | {ms(solve)} | {ms(build)} | {ms(pcs)} | {ms(ksp)} | {ms(pca)} | "
          f"{'' if pcs is None else f'{pcs / solve * 100:.0f} %'} | {'' if fs is None else f'{fs * 100:.0f} %'} |")
    w("")


def _where_the_time_goes(w, recs, classic):
    small, large = recs[0], recs[-1]

    w("## Where the time goes")
    w("")
    shares = {s: large["stage_seconds_per_particle_step"].get(s, 0.0) / large["stage_sum_seconds_per_particle_step"]
              for s in STAGES}
    order = sorted(STAGES, key=lambda s: -shares[s])
    w(f"At {fmt_n(large['n_particles'])} particles the stages take, in order: " +
      ", ".join(f"{s} {shares[s] * 100:.0f} %" for s in order if shares[s] > 0) + ".")
    w("")
    w("Inside the `solve` stage (PETSc `-log_view` events of the measured steps, run B minus run A, in ms per")
    w("step). `PCSetUp` (the copy of the matrix to hypre's format and the BoomerAMG setup) and `KSPSolve` (the Krylov")
    w("iterations, of which `PCApply` is the V-cycles) are separate events; the rest of the stage is building the")
    w("PETSc matrix from isph's CSR arrays (create, preallocate, insert, assemble) and copying the vectors.")
    w("")
    _solve_table(w, recs)
    ev = large.get("petsc_events_seconds_per_step", {})
    if ev.get("PCSetUp") and ev.get("KSPSolve"):
        solve = large["stage_seconds_per_particle_step"]["solve"] * large["n_particles"]
        pcs = ev["PCSetUp"]["seconds_per_step"]
        ksp = ev["KSPSolve"]["seconds_per_step"]
        w(f"At {fmt_n(large['n_particles'])} particles the BoomerAMG setup (rebuilt at most every "
          f"`pressure_solver.reuse_preconditioner` steps, and at reorders and frames) is "
          f"{pcs / solve * 100:.0f} % of the solve stage and "
          f"{pcs / large['seconds_per_step'] * 100:.0f} % of the whole step; the CG iterations "
          f"({large['ppe_iterations_mean']:.1f} per step in this window, started from the previous pressure) "
          f"are {ksp / solve * 100:.0f} % of the stage and building the PETSc matrix "
          f"{(solve - pcs - ksp) / solve * 100:.0f} %. The PPE rows carry {large['ppe_nnz_per_row']:.1f} "
          "nonzeros against 5 for the floor's 5-point stencil, which makes the AMG setup (Galerkin products) "
          "and every V-cycle several times dearer per unknown than the floor's.")
        w("")
    if classic:
        r0 = classic["runs"][0]
        n0 = r0["n_fluid"] + r0["n_wall"]
        w(f"Over a whole run the PPE needs more iterations than in this early window: the classic dam break "
          f"averages {r0['ppe_iterations_mean']:.1f} iterations per step (max {r0['ppe_iterations_max']}), "
          f"against {small['ppe_iterations_mean']:.1f} to {large['ppe_iterations_mean']:.1f} here, and its "
          f"time loop costs {r0['loop_wall_seconds'] / r0['steps'] / n0 * 1e6:.3g} us per particle-step "
          f"({r0['omp_threads']} thread, {fmt_n(n0)} particles) with the solve stage at "
          f"{r0['stage_seconds']['solve'] / sum(r0['stage_seconds'].values()) * 100:.0f} % of the time.")
        w("")


def _threads(w, run):
    w("## One or two threads")
    w("")
    th = run.get("threads") if run else None
    if th:
        one, two = th["one_thread"], th["two_threads"]
        w(f"At {fmt_n(th['n_particles'])} particles, microseconds per particle-step:")
        w("")
        w("| threads | full step | " + " | ".join(STAGES) + " | other load |")
        w("|" + "---|" * (3 + len(STAGES)))
        for r in (one, two):
            st = r["stage_seconds_per_particle_step"]
            w(f"| {r['omp_threads']} | **{us(r['seconds_per_particle_step'])}** | " +
              " | ".join(us(st.get(s)) for s in STAGES) + f" | {r['other_load_cores']:.2f} |")
        w("")
        w(f"Speed-up of the full step: {one['seconds_per_particle_step'] / two['seconds_per_particle_step']:.2f} x. "
          "The particle loops use OpenMP; the pressure solve (PETSc + hypre, one MPI process, hypre built "
          "without OpenMP) stays serial, so it bounds the speed-up. On a 2-core machine that is also running "
          "other jobs the second thread competes with them: read this comparison with the *other load* column.")
        w("")
    else:
        w("Not measured in this run (the full run measures 1 vs 2 threads at 160k particles).")
        w("")


def _classic(w, classic):
    w("## Time to solution: the classic dam break")
    w("")
    w("`cases/dam_break_classic.yaml`: a water column 1 m wide and 2 m high against the left wall of a tank 4 m")
    w("wide (lid at 4 m), spacing 0.01 m (20 000 fluid particles), run to t = 1 s with the case's own output (frames")
    w("every 0.05 s, probes and gauges every 5 ms), default solver settings. *Wall time* is the whole `isph run`")
    w("process, start-up and output included; *time loop* is `summary.json` `wall_seconds`.")
    w("")
    if classic:
        w("| threads | wall time (s) | time loop (s) | steps | dt min .. max (ms) | PPE iterations mean (max) | "
          "peak RSS (MiB) | other load |")
        w("|---|---|---|---|---|---|---|---|")
        for r in classic["runs"]:
            mark = " †" if r.get("other_load_cores", 0) > LOAD_LIMIT else ""
            w(f"| {r['omp_threads']} | **{r['process_wall_seconds']:.1f}** | {r['loop_wall_seconds']:.1f} | "
              f"{r['steps']} | {r['dt_min'] * 1e3:.3g} .. {r['dt_max'] * 1e3:.3g} | "
              f"{r['ppe_iterations_mean']:.2f} ({r['ppe_iterations_max']}) | {r['peak_rss_bytes'] / 2**20:.0f} | "
              f"{r['other_load_cores']:.2f}{mark} |")
        w("")
        r0 = classic["runs"][0]
        tot = sum(v for k, v in r0["stage_seconds"].items())
        w(f"Stages of the {r0['omp_threads']}-thread run: " + ", ".join(
            f"{k} {v:.1f} s" for k, v in sorted(r0["stage_seconds"].items(), key=lambda kv: -kv[1]) if v > 0) +
          f" (total {tot:.1f} s).")
        w("")
        w(f"For scale (figures quoted in the issue, not measured here): DualSPHysics 5.4 (WCSPH, CPU build, 2 OpenMP")
        w(f"threads) needed {DUALSPHYSICS_SECONDS:.0f} s for this case on a 2-core machine of our kind, and PySPH's")
        w(f"iterative ISPH {PYSPH_SECONDS:.0f} s at the coarser spacing 0.015 m (about 8 900 fluid particles).")
        w("")
    else:
        w("Not run yet: `tools/bench --classic`.")
        w("")


def _scaling_tables(w, runs):
    """The step cost of the same case on 1, 2, ... ranks, and every stage on every rank."""
    base = next((r for r in runs if r["ranks"] == 1), None)
    w("| ranks | s per step | speed-up | efficiency | us per particle-step | PPE iterations | ghosts per step | "
      "imbalance mean (max) | rebalances | peak RSS, largest rank (MiB) | other load |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in runs:
        sp = base["seconds_per_step"] / r["seconds_per_step"] if base else None
        speedup = "" if sp is None else f"{sp:.2f} x"
        efficiency = "" if sp is None else f"{100 * sp / r['ranks']:.0f} %"
        mark = " †" if r.get("other_load_cores", 0) > LOAD_LIMIT else ""
        w(f"| {r['ranks']} | {r['seconds_per_step']:.3f} | {speedup} | {efficiency} | "
          f"{us(r['seconds_per_particle_step'])} | {r['ppe_iterations_mean']:.2f} | {r['ghosts_per_step']:.0f} | "
          f"{r['imbalance_mean']:.3f} ({r['imbalance_max']:.3f}) | {r['rebalances']} | "
          f"{r['peak_rss_bytes_largest_rank'] / 2**20:.0f} | {r['other_load_cores']:.2f}{mark} |")
    w("")
    rounds = [r for r in runs if len(r.get("seconds_per_step_rounds", [])) > 1]
    if rounds:
        w(f"Each row is the fastest of {len(rounds[0]['seconds_per_step_rounds'])} rounds, the configurations "
          "alternated in order from round to round (seconds per step of every round: " +
          "; ".join(f"{r['ranks']} rank(s) " + " / ".join(f"{x:.3f}" for x in r["seconds_per_step_rounds"])
                    for r in rounds) + "); the stages are those of the fastest round.")
        w("")
    w("Stage seconds per step on each rank (the spread between ranks is the imbalance of that stage):")
    w("")
    stages = [s for s in STAGES if any(s in r["stage_seconds_per_step_per_rank"] for r in runs)]
    w("| ranks | rank | " + " | ".join(stages) + " |")
    w("|---|---|" + "---|" * len(stages))
    for r in runs:
        per = r["stage_seconds_per_step_per_rank"]
        for k in range(r["ranks"]):
            w(f"| {r['ranks']} | {k} | " + " | ".join(f"{per[s][k]:.3f}" if s in per else "" for s in stages) + " |")
    w("")


def _parallel(w, par):
    w("## Parallel runs (MPI)")
    w("")
    if not par:
        w("Not measured yet: `tools/bench --parallel`.")
        w("")
        return
    w(f"`{par['command']}`, {par['started']} to {par['finished']}; load average {par['loadavg_before'][0]:.2f} "
      f"before, {par['loadavg_after'][0]:.2f} after.")
    w("")
    _machine_lines(w, par["machine"], par["build"])
    w("")
    w("One MPI process per rank, one OpenMP thread each (`mpirun -np R`, Open MPI's shared-memory transport). The")
    w("particles are partitioned along a Hilbert curve into ranges of equal weight (docs/parallel.md); the PPE is one")
    w("PETSc matrix over all ranks, BoomerAMG runs on all of them. Seconds per step are rank 0's `log.csv`")
    w("`step_seconds` (every rank takes part in the collectives of a step, so they are the step's wall time); the")
    w("stage columns are each rank's own clock (`summary.json` `stage_seconds_per_rank`), as in the size sweep run B")
    w("minus run A, per step. *Ghosts* are the particles received from other ranks at each neighbour update (the")
    w("halo volume; every `Halo::update` of a double field moves 8 bytes per ghost); *imbalance* is the largest rank")
    w("weight over the mean, at the migration steps.")
    w("")
    strong = par.get("strong", [])
    if strong:
        w(f"### Strong scaling, {fmt_n(strong[0]['n_particles'])} particles")
        w("")
        _scaling_tables(w, strong)
    for c in par.get("ceiling", []):
        each = " / ".join(f"{s:.3f}" for s in c["seconds_per_step_each"])
        w(f"**The machine's ceiling.** {c['copies']} independent 1-rank copies of the same run at once (no MPI "
          f"between them, nothing shared but the machine) take {each} s per step each, against "
          f"{c['seconds_per_step_alone']:.3f} s for the 1-rank run alone: {c['slowdown']:.2f} x its time, a ceiling "
          f"of {c['ceiling_speedup']:.2f} x for {c['copies']} ranks.")
        alone_rounds = c.get("seconds_per_step_alone_rounds", [c["seconds_per_step_alone"]])
        spread = max(alone_rounds) / min(alone_rounds)
        if len(alone_rounds) > 1 and c["slowdown"] <= spread:
            w(f"The copies ran once, the 1-rank run alone is the fastest of {len(alone_rounds)} rounds, and those "
              f"rounds alone spread by {spread:.2f} x ({' / '.join(f'{x:.3f}' for x in alone_rounds)} s): a slowdown "
              "within that spread is this VM's variation, not evidence of contention. The quiet single-round "
              "measurement of the same ceiling is in docs/parallel.md.")
        elif c["slowdown"] > 1.05:
            w("The processes compete for memory bandwidth and the last-level cache, which the sparse matrix-vector "
              "products of AMG and the neighbour sums are bound by: no partition or communication scheme can beat "
              "that ceiling here.")
        else:
            w("No contention: the copies step as fast as one alone, within the machine's run-to-run variation "
              f"(docs/parallel.md). Memory bandwidth does not bind {c['copies']} processes here, so what "
              f"{c['copies']} ranks lose against {c['copies']} x is the code's: the stages that do not halve (the "
              "stage table above), communication and waiting at the collectives.")
        w("")
    weak = par.get("weak", [])
    if len(weak) == 2:
        one, many = weak
        eff = one["seconds_per_step"] / many["seconds_per_step"]
        w(f"### Weak scaling, {fmt_n(one['n_particles'])} particles per rank")
        w("")
        w("| ranks | particles | s per step | efficiency | ghosts per step | other load |")
        w("|---|---|---|---|---|---|")
        for r, e in ((one, 1.0), (many, eff)):
            w(f"| {r['ranks']} | {fmt_n(r['n_particles'])} | {r['seconds_per_step']:.3f} | {100 * e:.0f} % | "
              f"{r['ghosts_per_step']:.0f} | {r['other_load_cores']:.2f} |")
        w("")
    three_d = par.get("three_d", [])
    if three_d:
        w(f"### 3D: {three_d[0]['case']}, {fmt_n(three_d[0]['n_particles'])} particles "
          f"(dx = {three_d[0]['particle_spacing'] * 1e3:.0f} mm)")
        w("")
        _scaling_tables(w, three_d)
    classics = par.get("classic", [])
    if classics:
        w("### Time to solution on several ranks: the classic dam break")
        w("")
        w("| ranks | wall time (s) | time loop (s) | steps | PPE iterations mean (max) | ghosts per step | "
          "imbalance mean | peak RSS, largest rank (MiB) | other load |")
        w("|---|---|---|---|---|---|---|---|---|")
        for r in classics:
            mark = " †" if r.get("other_load_cores", 0) > LOAD_LIMIT else ""
            part = r.get("partition", {})
            w(f"| {r['ranks']} | **{r['process_wall_seconds']:.1f}** | {r['loop_wall_seconds']:.1f} | {r['steps']} | "
              f"{r['ppe_iterations_mean']:.2f} ({r['ppe_iterations_max']}) | {part.get('ghosts_per_step', 0):.0f} | "
              f"{part.get('imbalance_mean', 1.0):.3f} | {r['peak_rss_bytes_largest_rank'] / 2**20:.0f} | "
              f"{r['other_load_cores']:.2f}{mark} |")
        w("")
        w("The 1-rank row is the present code. The single-process runs of [Time to solution](#time-to-solution-the-"
          "classic-dam-break) and of the size sweep are older (their dates are in [Runs on this page]"
          "(#runs-on-this-page), with their commits) and predate the ISPH core of the ISPH-core issue, which takes "
          "more steps and more work per step on this case (implicit wall unknowns, GMRES, shifting on).")
        w("")
        for r in classics:
            per = r.get("stage_seconds_per_rank", {})
            if r["ranks"] > 1 and per:
                w(f"Stages on each of the {r['ranks']} ranks (s): " + "; ".join(
                    f"{s} " + " / ".join(f"{v:.1f}" for v in per[s]) for s in STAGES + ["output"] if s in per) + ".")
                w("")
    w("### Targets")
    w("")
    w("| target | measured | verdict |")
    w("|---|---|---|")
    if strong:
        base = next((r for r in strong if r["ranks"] == 1), None)
        two = next((r for r in strong if r["ranks"] == 2), None)
        if base and two:
            sp = base["seconds_per_step"] / two["seconds_per_step"]
            w(f"| strong scaling 1 -> 2 ranks at {fmt_n(two['n_particles'])} particles >= {STRONG_TARGET} x | "
              f"{base['seconds_per_step']:.3f} -> {two['seconds_per_step']:.3f} s per step: {sp:.2f} x | "
              f"{status(sp >= STRONG_TARGET)} |")
            for c in par.get("ceiling", []):
                if c["copies"] == 2:
                    w(f"| (the machine's ceiling for 2 ranks, two independent copies at once) | "
                      f"{c['ceiling_speedup']:.2f} x; measured / ceiling {sp / c['ceiling_speedup']:.2f} | |")
    two = next((r for r in classics if r["ranks"] == 2), None)
    if two:
        t = two["process_wall_seconds"]
        w(f"| classic dam break on 2 ranks <= {CLASSIC_TARGET_SECONDS:.0f} s (half of DualSPHysics' "
          f"{DUALSPHYSICS_SECONDS:.0f} s) | {t:.1f} s | {status(t <= CLASSIC_TARGET_SECONDS)} |")
    w("")


def _method(w, records):
    w("## Method")
    w("")
    if records:
        recs = sorted(records, key=lambda r: r["n_particles"])
        W, S = recs[0]["warmup_steps"], recs[0]["steps"]
    else:
        W, S = 5, 20
    w("**Sizes.** `cases/dam_break.yaml` (column 0.6 m x 0.3 m in a 1.61 m x 1.0 m tank, 3 wall layers) is scaled by")
    w("`--set particle_spacing=dx` with dx = 0.3 m / k, k chosen so that fluid + wall particles come closest to")
    w("10k, 40k, 160k, 640k (and 1M): the wall particles grow like 1/dx, the fluid like 1/dx^2, so the spacings are")
    w("not simply halved. The counts in the tables are `summary.json` `n_particles` (fluid + wall). The 1M size")
    w("runs only if 1.5 x isph's own estimate of 2500 bytes per particle fits in `MemAvailable`.")
    w("")
    w("**3D sizes.** `cases/dam_break_3d.yaml` is not scaled: only its `particle_spacing` is set (0.04 m and 0.02 m,")
    w("the spacings its header lists with their particle counts), and its time step follows the same rule with the")
    w("3D column's height, U = 2 sqrt(g 0.55 m) = 4.65 m/s. Everything else (warm-up, subtraction, the floor, with")
    w("`-dim 3`) is the same as for the 2D sizes, in the same `tools/bench` run unless `--no-3d` or `--only-3d`.")
    w("")
    w("**A fixed number of steps.** The time step is fixed through `time.dt_max` at dt = cfl h / U with cfl = 0.25,")
    w("h = 1.3 dx and U = 2 sqrt(g H) = 3.43 m/s (Ritter's front speed for H = 0.3 m), the step the CFL limit gives")
    w("once the surge runs; it is below every other limit during the measured window, and a run to `time.end = k dt`")
    w(f"takes exactly k steps (checked). The window is the first {W + S} steps of the collapse, t < 0.02 s at")
    w("every size: the column has just been released and the pressure is close to hydrostatic, so the PPE is")
    w("fully populated, and dt / h is the same at every size, so the sizes are compared like for like. Mean PPE")
    w("iterations over a whole run are in the classic table for comparison.")
    w("")
    w(f"**Warm-up and subtraction.** For each size two runs are made with the same dt: A takes the {W} warm-up steps")
    w(f"(the first solve starts from p = 0, the first steps fault in memory), B takes {W} + {S}. Both run with")
    w("`--set output.frames=false --set output.probe_interval=1000 --set time.output_interval=1000` (no frame")
    w("output, probes only at the start and end) and `-log_view`. Then")
    w("")
    w(f"- `seconds_per_particle_step` = mean of `log.csv` `step_seconds` over B's steps {W + 1} .. {W + S}, divided")
    w("  by N (the step's scheme stages, the state check and the neighbour update; output excluded);")
    w("- `stage_seconds_per_particle_step[s]` = (B `stage_seconds[s]` - A `stage_seconds[s]`) / S / N from")
    w("  `summary.json` (the same clocks as the `isph*` events of `-log_view`; `stage_seconds` are cumulative over a")
    w("  run, so the subtraction removes the warm-up steps and the initial neighbour search);")
    w("- `ppe_iterations_mean`: mean `log.csv` `ksp_iterations` over the measured steps;")
    w("- `ppe_nnz_per_row`: `total: nonzeros` / `rows` that `-ppe_ksp_view_mat ::ascii_info` prints for the last")
    w("  solve of run A (only in run A, so that B is not disturbed); the PPE has one row per fluid particle and per")
    w("  wet wall particle (a wall particle with a fluid neighbour), so the rows move with the water;")
    w("  `ppe_unknowns_mean` is the mean number of rows over run A's solves;")
    w("- `peak_rss_bytes`: peak resident set of the run-B process (`ru_maxrss` from `wait4`, the number")
    w("  `/usr/bin/time -v` prints as *Maximum resident set size*). It includes the fixed cost of PETSc, MPI and")
    w("  HDF5 (tens of MiB), which dominates at small N; the *incremental* bytes per added particle in the memory")
    w("  plot removes it;")
    w("- the PETSc events inside the solve stage (`PCSetUp`, `PCApply`, `MatMult`) from `-log_view`, B minus A.")
    w("")
    w("**The floor.** `build/tools/bench_floor -n N` (`tools/bench_floor.c`, built with the same PETSc) solves the")
    w("5-point Laplacian on rows of ceil(sqrt(N)) points (Dirichlet boundary; for the 3D sizes `-dim 3`, the")
    w("7-point Laplacian on planes of ceil(cbrt(N))^2 points) with N = the PPE's mean number of unknowns over run")
    w("A's solves, random right-hand side, zero initial guess, KSPCG + PCHYPRE BoomerAMG with hypre's")
    w("own defaults (Falgout coarsening, classical interpolation, symmetric-SOR/Jacobi smoothing, strong threshold")
    w("0.25: a good AMG for the 5-point stencil; isph's PPE uses HMIS, ext+i and P_max 4 instead, chosen in")
    w("[Levers](#levers)) and isph's `pressure_solver.rtol` = 1e-8. It times `KSPSetUp` (the AMG setup) and `KSPSolve` separately; the")
    w("floor per unknown is the median of (setup + solve) / N over at least 3 repeats and at least 2 s of solves")
    w("(the split into setup and solve shows their separate medians). isph's solve stage additionally copies its")
    w("matrix into PETSc every step, and starts its Krylov method (GMRES) from the previous pressure instead of zero.")
    w("")
    w("**Load.** For every run the script reads the machine's busy CPU time from `/proc/stat` before and after and")
    w("subtracts the run's own CPU time: *other load* is what other processes used, in cores, on average.")
    w("")
    w("**Threads.** The main table uses `OMP_NUM_THREADS=1`. The thread comparison reruns one size with 2 threads.")
    w("")


def _lever_set(w, image_dir, name, command):
    """One lever set's table from its copy in docs/images/benchmarks/ (refreshed from the work directory when that
    holds a newer run, so that `tools/bench --parallel` alone keeps the committed levers), or the command that
    measures it."""
    levers = load(os.path.join(image_dir, name))
    if levers:
        render_levers(w, levers)
    else:
        w(f"Not measured yet: `{command}`.")
        w("")


def _levers(w, work, image_dir):
    w("## Levers")
    w("")
    for name in ("levers.json", "levers_3d.json"):
        if os.path.exists(os.path.join(work, name)):
            shutil.copy2(os.path.join(work, name), os.path.join(image_dir, name))
    _lever_set(w, image_dir, "levers.json", "tools/bench_levers")
    w("### 3D BoomerAMG settings")
    w("")
    w("The same kind of study on the 3D dam break (`tools/benchmarks/levers_3d.py` says why 3D gets its own set):")
    w("the strong threshold, aggressive coarsening, the coarsening and the interpolation of BoomerAMG.")
    w("")
    _lever_set(w, image_dir, "levers_3d.json", "tools/bench_levers --3d")


def render(work, root=ROOT):
    """Write docs/benchmarks.md under `root` and its plots from the JSON files in `work`; copy the JSON files to
    docs/images/benchmarks/."""
    image_dir = os.path.join(root, "docs", "images", "benchmarks")
    os.makedirs(image_dir, exist_ok=True)
    names = ("bench.json", "bench_run.json", "bench_3d.json", "classic.json", "parallel.json")
    for name in names:
        if os.path.exists(os.path.join(work, name)):
            shutil.copy2(os.path.join(work, name), os.path.join(image_dir, name))
    # A section whose runs were not repeated in `work` keeps the copy committed with the page (e.g. after
    # `tools/bench --parallel` alone).
    records, run, three_d, classic, par = (load(os.path.join(image_dir, name)) for name in names)
    if records:
        plot(records, image_dir)
    L = []
    w = L.append
    _title(w, records, classic, three_d)
    _how_to_run(w)
    _runs_on_page(w, run, classic, three_d)
    if records:
        recs = sorted(records, key=lambda r: r["n_particles"])
        _cost(w, recs)
    else:
        w("## Cost per particle and step")
        w("")
    _three_d(w, three_d, run, records)
    if records:
        _targets(w, recs, run, classic)
        _where_the_time_goes(w, recs, classic)
        _threads(w, run)
    _classic(w, classic)
    _parallel(w, par)
    _method(w, records)
    _levers(w, work, image_dir)
    write_text(os.path.join(root, "docs", "benchmarks.md"), "\n".join(L))


def main(argv):
    """tools/bench_report.py [WORK_DIR]"""
    render(argv[1] if len(argv) > 1 else os.path.join(ROOT, "out", "bench"), ROOT)
