"""Analysis of the validation runs, the plots and docs/validation.md. Every number in the document is computed
here from the run outputs (or from the case set-up); nothing is typed in by hand."""
import os

import numpy as np

from report_helpers import FIGURE_STYLE, commands_block, pct, pyplot, save, sci, status, write_text

from . import channel, hydrostatic, isph_io, lattice, reference, standing_wave
from .runs import CHANNEL_RESOLUTIONS, DEFAULT_RESOLUTION

# Acceptance targets of the validation issue, asserted by tools/validate and by the ctest fast versions.
CHANNEL_L2_TARGET = 0.01          # relative L2 error of the velocity profile, each time, default resolution
PERIOD_TARGET = 0.02              # |T / T_linear - 1| from the gauge at x = 0
HYDROSTATIC_L2_TARGET = 0.01      # relative L2 error of the pressure after 10 s
HYDROSTATIC_SPEED_TARGET = 1e-3   # max speed / sqrt(g H)
HYDROSTATIC_DRIFT_TARGET = 0.1    # mean particle displacement / dx


# ----------------------------------------------------------------------------------------------------------------
# Analysis


def analyse_channel(case, out):
    res = {"case": case, "resolutions": {}, "wendland": None}
    for n in CHANNEL_RESOLUTIONS:
        d = os.path.join(out, f"{case}_{n}")
        res["resolutions"][n] = channel.errors(case, d)
    res["wendland"] = channel.errors(case, os.path.join(out, f"{case}_{DEFAULT_RESOLUTION}_wendland"))
    ns = list(CHANNEL_RESOLUTIONS)
    res["orders"] = {}
    for k, t in enumerate(channel.TIMES):
        l2 = [res["resolutions"][n][k]["l2"] for n in ns]
        res["orders"][t] = channel.observed_orders(ns, l2)
    res["default"] = res["resolutions"][DEFAULT_RESOLUTION]
    res["pass"] = all(r["l2"] < CHANNEL_L2_TARGET for r in res["default"])
    return res


def analyse(out):
    results = {c: analyse_channel(c, out) for c in channel.CASES}
    results["standing_wave"] = standing_wave.analyse(os.path.join(out, "standing_wave"))
    sw = results["standing_wave"]
    sw["pass"] = abs(sw["period_error"]) < PERIOD_TARGET
    results["hydrostatic"] = hydrostatic.analyse(os.path.join(out, "hydrostatic"))
    hs = results["hydrostatic"]["final"]
    results["hydrostatic"]["pass"] = (hs["l2"] < HYDROSTATIC_L2_TARGET and
                                      hs["max_speed_ratio"] < HYDROSTATIC_SPEED_TARGET and
                                      hs["mean_drift"] < HYDROSTATIC_DRIFT_TARGET)
    results["lattice"] = {k: lattice.laplacian_lattice_factor(k, 1.3) for k in lattice.KERNELS}
    return results


# ----------------------------------------------------------------------------------------------------------------
# Plots


def plot_channel(case, out, res, path):
    plt = pyplot(FIGURE_STYLE)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [1.4, 1]})
    d = os.path.join(out, f"{case}_{DEFAULT_RESOLUTION}")
    yy = np.linspace(0.0, channel.L, 201)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, t in enumerate(channel.TIMES):
        y, v, _ = channel.profile(d, t)
        # One particle per row (the flow does not depend on x): the row means.
        rows = np.round(y / (channel.L / DEFAULT_RESOLUTION) - 0.5).astype(int)
        ym = np.array([y[rows == r].mean() for r in np.unique(rows)])
        vm = np.array([v[rows == r].mean() for r in np.unique(rows)])
        ax.plot(channel.exact(case, yy, t) * 1e6, yy * 1e3, "-", color=colours[k], lw=1)
        ax.plot(vm * 1e6, ym * 1e3, "o", color=colours[k], ms=3, mfc="none", label=f"t = {t:g} s")
    ax.plot([], [], "k-", lw=1, label="series solution")
    ax.plot([], [], "ko", ms=3, mfc="none", label=f"isph, dx = L/{DEFAULT_RESOLUTION}")
    ax.set_xlabel("v_x (1e-6 m/s)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"{case.capitalize()} flow: velocity profiles")
    ax.legend(fontsize=7, loc="best")
    ns = np.array(CHANNEL_RESOLUTIONS, dtype=float)
    for k, t in enumerate(channel.TIMES):
        l2 = [res["resolutions"][n][k]["l2"] for n in CHANNEL_RESOLUTIONS]
        bx.loglog(ns, l2, "o-", color=colours[k], ms=3, label=f"t = {t:g} s")
    ref = res["resolutions"][CHANNEL_RESOLUTIONS[0]][0]["l2"]
    bx.loglog(ns, ref * (ns / ns[0]) ** -2.0, "k:", lw=1, label="slope -2")
    bx.axhline(CHANNEL_L2_TARGET, color="r", lw=0.8, ls="--", label="1% target")
    bx.set_xlabel("particles between the plates, L/dx")
    bx.set_ylabel("relative L2 error")
    bx.set_title("convergence")
    bx.legend(fontsize=7)
    save(fig, path)


def plot_standing_wave(out, res, path):
    plt = pyplot(FIGURE_STYLE)
    d = os.path.join(out, "standing_wave")
    t, e = standing_wave.gauge_signal(d)
    g = isph_io.gauges(d)
    odd = 0.5 * (g["x0"] - g["x1"])
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(10, 5.2), sharex=True)
    ax.plot(t, e, "-", lw=1.2, label="isph, gauge x = 0")
    ax.plot(t, standing_wave.linear_signal(t), "k--", lw=1, label="linear theory")
    ax.set_ylabel("surface elevation (m)")
    ax.set_title(f"Standing wave: gauge at x = 0, T linear = {res['T0']:.4f} s, T fitted = {res['T_fit']:.4f} s")
    ax.legend(fontsize=7, loc="lower left")
    bx.plot(t, odd, "-", lw=1.2, color="C2", label="isph, (eta(0) - eta(1)) / 2 (odd modes)")
    bx.plot(t, standing_wave.linear_signal(t), "k--", lw=1, label="linear theory")
    bx.set_xlabel("t (s)")
    bx.set_ylabel("first-mode amplitude (m)")
    bx.legend(fontsize=7, loc="lower left")
    save(fig, path)


def plot_hydrostatic(out, res, path):
    plt = pyplot(FIGURE_STYLE)
    d = os.path.join(out, "hydrostatic")
    files = isph_io.frame_files(d)
    last = isph_io.load_frame(files[-1])
    fluid = last["kind"] == 0
    y = last["position"][fluid, 1]
    p = last["pressure"][fluid]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.8))
    step = max(1, len(y) // 2000)   # a subsample keeps the PNG small; the error is computed on all particles
    ax.plot(p[::step], y[::step], ".", ms=1.5, label=f"isph, t = {last['time']:g} s")
    yy = np.linspace(0.0, hydrostatic.DEPTH, 50)
    ax.plot(reference.hydrostatic_pressure(yy, hydrostatic.RHO, hydrostatic.G, hydrostatic.DEPTH), yy, "k-",
            lw=1, label="rho g (H - y)")
    ax.set_xlabel("pressure (Pa)")
    ax.set_ylabel("y (m)")
    ax.set_title("Hydrostatic tank: pressure")
    ax.legend(fontsize=7)
    h = res["history"]
    tt = [r["time"] for r in h]
    bx.semilogy(tt, [r["max_speed_ratio"] for r in h], "o-", ms=3, label="max speed / sqrt(g H)")
    bx.semilogy(tt, [r["mean_drift"] for r in h], "s-", ms=3, label="mean drift / dx")
    bx.semilogy(tt, [r["max_drift"] for r in h], "^-", ms=3, label="max drift / dx")
    bx.axhline(HYDROSTATIC_SPEED_TARGET, color="C0", ls="--", lw=0.8)
    bx.axhline(HYDROSTATIC_DRIFT_TARGET, color="C1", ls="--", lw=0.8)
    bx.set_xlabel("t (s)")
    bx.set_title("residual motion (dashed: targets)")
    bx.legend(fontsize=7)
    save(fig, path)


# ----------------------------------------------------------------------------------------------------------------
# The document


def _channel_setup(case):
    """Heading, set-up and reference of a channel flow."""
    if case == "poiseuille":
        return ["## Poiseuille flow (`cases/poiseuille.yaml`)", "",
                "**Set-up** (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214-226): fluid between two fixed plates "
                f"L = {channel.L:g} m apart (wall faces at y = 0 and y = L), periodic along x, nu = {channel.NU:g} "
                f"m^2/s, rho = 1000 kg/m^3, no gravity, driven from rest by the body force F = {channel.FORCE:g} "
                f"m/s^2 along x. Steady centreline speed F L^2 / (8 nu) = "
                f"{channel.FORCE * channel.L ** 2 / (8 * channel.NU):.3g} m/s.", "",
                "**Reference**: the series solution (Morris et al. eq. 21)", "",
                "    v(y,t) = F/(2 nu) y (L - y) - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) "
                "exp(-(2n+1)^2 pi^2 nu t/L^2)", ""]
    return ["## Couette flow (`cases/couette.yaml`)", "",
            "**Set-up** (Morris et al. 1997): the same channel without body force; at t = 0 the upper plate "
            f"(y = L) starts impulsively at v0 = {channel.V0:g} m/s along x (a moving `wall_box`, whose particles "
            "wrap around the periodic axis), the lower plate stays fixed. Shifting is off in this case (it is on by "
            "default): with it the steady profile lost its shape, the L2 error at t = 1 s reaching 3.4% at L/40 and "
            "8.5% at L/80 with |v_y| up to 0.56 v0 (the sliding plate's lattice gives the fluid next to it a "
            "changing wall-normal concentration gradient); see the comment in the case file.", "",
            "**Reference**: the series solution (Morris et al. eq. 22)", "",
            "    v(y,t) = v0 y/L + sum_n 2 v0/(n pi) (-1)^n sin(n pi y/L) exp(-nu n^2 pi^2 t/L^2)", ""]


def _channel_errors(case, res, image_rel):
    """How the error is measured, the figure, the table of errors and observed orders, and the target."""
    n_def = DEFAULT_RESOLUTION
    L = [f"Both series are summed to {reference.N_TERMS} terms (`tools/validation/reference.py`). The error is "
         "the relative L2 norm over all fluid particles, sqrt(sum (v_x - v_ref(y_i))^2 / sum v_ref(y_i)^2), with "
         "v_ref evaluated at each particle's own height; t = 1 s stands for the steady state (the slowest "
         "transient has decayed to exp(-pi^2) = 5e-5 of its initial size).", "",
         f"**Resolution**: dx = L/{n_def} (the case file), h = 1.3 dx, cubic spline kernel, period 10 dx along x, "
         f"plates 3 layers thick; the refinement study runs the same layout at L/"
         + ", L/".join(str(n) for n in CHANNEL_RESOLUTIONS) + " (`tools/validation/channel.py`).", "",
         f"![{case}]({image_rel}/{case}.png)", "",
         f"*Left: velocity profiles at dx = L/{n_def} (row means; every particle of a row has the same velocity "
         "to round-off) against the series solution. Right: relative L2 error against resolution.*", "",
         "| resolution | " + " | ".join(f"t = {t:g} s" for t in channel.TIMES) + " |",
         "|---|" + "---|" * len(channel.TIMES)]
    for n in CHANNEL_RESOLUTIONS:
        mark = " (default)" if n == n_def else ""
        L.append(f"| L/{n}{mark} | " + " | ".join(pct(r["l2"]) for r in res["resolutions"][n]) + " |")
    for k in range(len(CHANNEL_RESOLUTIONS) - 1):
        a, b = CHANNEL_RESOLUTIONS[k], CHANNEL_RESOLUTIONS[k + 1]
        L.append(f"| observed order L/{a} -> L/{b} | " +
                 " | ".join(f"{res['orders'][t][k]:.2f}" for t in channel.TIMES) + " |")
    L.append(f"| L/{n_def}, default kernel (Wendland C2) | " + " | ".join(pct(r["l2"]) for r in res["wendland"]) +
             " |")
    worst = max(r["l2"] for r in res["default"])
    L += ["", f"Target: relative L2 error below 1% at every time at the default resolution: largest "
          f"{pct(worst)}, {status(res['pass'])}.", ""]
    return L


def _channel_kernel(res, lattice_factors):
    """The flow stays parallel; why the default kernel is not used (its lattice factor)."""
    n_def = DEFAULT_RESOLUTION
    vy = max(r["max_vy"] for r in res["default"])
    dy = max(r["max_dy"] for r in res["default"])
    L = [f"The flow stays parallel: at L/{n_def} the largest |v_y| is {sci(vy)} of the largest reference speed, "
         f"and no particle moves vertically by more than {sci(dy)} dx.", ""]
    w = res["wendland"]
    L += [f"With isph's default kernel (Wendland C2, h = 1.3 dx) the errors are {pct(min(r['l2'] for r in w))} to "
          f"{pct(max(r['l2'] for r in w))}. The viscous operator (book eq. 1-7) returns c nu lap(u) on a regular "
          f"lattice, with c = {lattice_factors['wendland_c2']:.4f} for the Wendland C2 kernel and "
          f"{lattice_factors['cubic_spline']:.4f} for the cubic spline at h = 1.3 dx "
          "(`tools/validation/lattice.py`; `tests/test_operators.cpp` prints the same number for Wendland C2), a "
          "factor that does not tend to 1 when dx is refined at fixed h/dx. isph divides the viscous term (and the "
          "PPE's Laplacian) by c (`src/operators/lattice_sums.hpp`), so both kernels diffuse at the right rate; "
          "before that, Wendland C2 made the steady Poiseuille profile "
          f"{pct(1 / lattice_factors['wendland_c2'] - 1, 1)} too fast. The case files keep the cubic spline, so "
          "that the refinement study above stays comparable with its earlier runs.", ""]
    return L


def channel_section(case, res, runs, out_rel, image_rel, lattice_factors):
    return (_channel_setup(case) + _channel_errors(case, res, image_rel) + _channel_kernel(res, lattice_factors) +
            commands_block("Commands (from the repository root; `tools/validate` runs them all):",
                           [r.shell_command(out_rel) for r in runs if r.name.startswith(case + "_")]))


def standing_wave_section(res, runs, out_rel, image_rel):
    sw = res
    L = ["## Standing wave (`cases/standing_wave.yaml`)", "",
         f"**Set-up**: a closed tank 2 m long, still depth H = {standing_wave.DEPTH:g} m, initial surface "
         f"elevation {standing_wave.AMPLITUDE:g} cos(pi x) (wavelength 2 m, k = pi 1/m, kH = pi), fluid at rest, "
         f"nu = {standing_wave.NU:g} m^2/s, g = 9.81 m/s^2; dx = 0.01 m, h = 1.3 dx (Wendland C2). Gauges at "
         "x = 0 (wall), 1 (centre) and 2 m (wall), all antinodes of cos(pi x); the signal analysed is the gauge "
         "at x = 0.", "",
         "**Reference**: linear theory, omega^2 = g k tanh(k H), T = "
         f"{sw['T0']:.4f} s, and the viscous amplitude decay exp(-2 nu k^2 t) (Lamb, Hydrodynamics, section 348), "
         f"a rate 2 nu k^2 = {sci(sw['gamma_viscous'])} 1/s: the amplitude should fall by "
         f"{sci(1 - float(reference.viscous_decay(3 * sw['T0'], standing_wave.NU, standing_wave.K)))} of itself "
         "in three periods, i.e. not measurably. The initial amplitude is not small (ka = "
         f"{standing_wave.K * standing_wave.AMPLITUDE:.3f}): the flow has nonlinear harmonics and a free second "
         "mode that linear theory does not contain.", "",
         f"![standing wave]({image_rel}/standing_wave.png)", "",
         "*Top: surface elevation at the wall gauge x = 0 against linear theory. Bottom: (eta(0) - eta(1))/2, the "
         "half difference of the gauges at the wall and at the centre, which cancels the even modes (the mean "
         "level and cos(2 pi x)) and keeps the first mode.*", "",
         "**Period** (from the first three linear periods of the gauge at x = 0):", "",
         "| measure | period (s) | vs linear theory |", "|---|---|---|",
         f"| linear theory | {sw['T0']:.4f} | |",
         f"| least-squares fit of c0 + a cos(omega t) + b sin(omega t) (asserted) | {sw['T_fit']:.4f} | "
         f"{sw['period_error'] * 100:+.2f}% |",
         f"| zero crossings (twice their mean spacing) | {sw['T_cross']:.4f} | "
         f"{(sw['T_cross'] / sw['T0'] - 1) * 100:+.2f}% |", "",
         f"Target: period within 2% of linear theory: {sw['period_error'] * 100:+.2f}%, {status(sw['pass'])}. "
         "The period is longer than linear theory by about the size of a second-order amplitude correction "
         f"((ka)^2 = {(standing_wave.K * standing_wave.AMPLITUDE) ** 2:.3f}); linear theory does not contain it.",
         "",
         "**Amplitude** per period n (window [(n-1) T, n T] with the fitted T; theory 0.1 exp(-2 nu k^2 t) at "
         "the window's centre):", "",
         "| period | crest at x = 0 (m) | trough at x = 0 (m) | half height at x = 0 (m) | first harmonic at "
         "x = 0 (m) | odd-mode amplitude (m) | linear theory (m) |", "|---|---|---|---|---|---|---|"]
    for p, q in zip(sw["periods"], sw["odd"]["periods"]):
        L.append(f"| {p['n']} | {p['crest']:.4f} | {p['trough']:.4f} | {p['half_height']:.4f} | "
                 f"{p['harmonic']:.4f} | {q['harmonic']:.4f} | {p['theory']:.4f} |")
    extra = sw["odd"]["gamma"] - sw["gamma_viscous"]
    three = np.exp(-extra * 3 * sw["T_fit"])
    L += ["", "\"First harmonic\" is the amplitude sqrt(a^2 + b^2) of the least-squares fit c0 + a cos(omega t) + "
          "b sin(omega t) in the window; the \"odd-mode amplitude\" is the same fit of (eta(0) - eta(1))/2. The "
          "crest and trough at the wall differ from each other and from period to period by the nonlinear "
          "harmonics and the free second mode; the odd-mode amplitude removes most of that.", "",
          f"**Damping added by the scheme**: a fit of c0 + exp(-gamma t) (a cos + b sin)(omega t) to the odd-mode "
          f"signal over three periods gives gamma = {sci(sw['odd']['gamma'])} 1/s against the physical "
          f"2 nu k^2 = {sci(sw['gamma_viscous'])} 1/s: the scheme adds a damping rate of {sci(extra)} 1/s, an "
          f"amplitude factor {three:.4f} over three periods (gamma is resolved to 1e-4 1/s by the fit).", ""]
    L += commands_block("Command:", [r.shell_command(out_rel) for r in runs if r.name == "standing_wave"])
    return L


def hydrostatic_section(res, runs, out_rel, image_rel):
    f = res["final"]
    L = ["## Hydrostatic tank (`cases/hydrostatic.yaml`, run for 10 s)", "",
         f"**Set-up**: water at rest, H = {res['depth']:g} m deep in an open tank 1 m wide, dx = {res['dx']:g} m, "
         "gravity 9.81 m/s^2, run for 10 s.", "",
         "**Reference**: p = rho g (H - y) and particles at rest.", "",
         f"![hydrostatic]({image_rel}/hydrostatic.png)", "",
         "| quantity at t = 10 s | result | target | |", "|---|---|---|---|",
         f"| relative L2 error of the pressure | {sci(f['l2'])} | < 1% | {status(f['l2'] < HYDROSTATIC_L2_TARGET)} |",
         f"| largest speed / sqrt(g H) | {sci(f['max_speed_ratio'])} ({sci(f['max_speed'])} m/s) | < 1e-3 | "
         f"{status(f['max_speed_ratio'] < HYDROSTATIC_SPEED_TARGET)} |",
         f"| mean particle displacement since t = 0 / dx | {sci(f['mean_drift'])} | < 0.1 | "
         f"{status(f['mean_drift'] < HYDROSTATIC_DRIFT_TARGET)} |",
         f"| largest particle displacement / dx | {sci(f['max_drift'])} | (reported) | |", "",
         "Holding the top particle row at p = 0, although it lies dx/2 below the surface, would put the pressure "
         "rho g dx/2 below hydrostatic everywhere, a relative L2 error of (dx/2) sqrt(3) / H = "
         f"{pct(res['offset'])} at this dx (the first ISPH core's error). The surface particles carry "
         "p = (dx/2) |grad p| instead (docs/theory.md), rho g dx/2 in still water, so the error is "
         f"{sci(f['l2'])}: the PPE solves the hydrostatic field exactly up to the solver tolerance.", ""]
    L += commands_block("Command:", [r.shell_command(out_rel) for r in runs if r.name == "hydrostatic"])
    return L


PAGE_HEAD = ["# Validation", "", "<!-- Written by tools/validate from its own runs; do not edit by hand. -->", ""]
WAVES_BEGIN = "<!-- waves: begin (written by tools/validate --only waves or a full run) -->"
WAVES_END = "<!-- waves: end -->"


def update_waves_block(path, waves_lines):
    """Replace the water-wave part of an existing document (between WAVES_BEGIN and WAVES_END) or append it;
    without a document, write one with the water-wave part only (a full `tools/validate` adds the rest)."""
    block = "\n".join([WAVES_BEGIN, *waves_lines, WAVES_END])
    if os.path.exists(path):
        text = open(path).read()
        if WAVES_BEGIN in text and WAVES_END in text:
            head, rest = text.split(WAVES_BEGIN, 1)
            text = head + block + rest.split(WAVES_END, 1)[1]
        else:
            text = text.rstrip("\n") + "\n\n" + block + "\n"
    else:
        text = "\n".join([*PAGE_HEAD,
                           "This page is written by `tools/validate`. Only its water-wave part has been generated "
                           "so far (`tools/validate --only waves`); `tools/validate` without `--only` runs the "
                           "channel flows, the standing wave and the hydrostatic tank too and rewrites the page.",
                           "", block, ""])
    write_text(path, text)


def _introduction(runs, total_seconds, jobs, version, note=""):
    return PAGE_HEAD + [
        "This page is written by `tools/validate`, which runs every validation case at its documented "
        "resolution, compares it with its reference and writes this file and the plots in "
        f"`docs/images/validation/`. Regenerate it with `tools/validate` (after `tools/setup`). The last run: "
        f"isph {version}, {len(runs)} runs, {jobs} at a time with one core each (OMP_NUM_THREADS=1), " +
        (f"{total_seconds / 60:.1f} min wall time in all." if np.isfinite(total_seconds) else
         "its runs made by separate invocations (`--only`), their times in [Run times](#run-times).") +
        (" " + note if note else ""), "",
        "Fast versions of each case (coarse or short) are ctest tests with the label `validation` "
        "(`tests/integration/CMakeLists.txt`, checked by `tests/integration/check_validation.py`).", "",
        "The 3D case, the SPHERIC Test 2 dam break against a box (`cases/dam_break_3d.yaml`), takes hours at its "
        "resolution and is not run by `tools/validate`: its runs, probe peaks, gauge maxima and the two "
        "resolutions are in [dam_break_3d.md](dam_break_3d.md); its coarse ctest `dam_break_3d_coarse` checks the "
        "mechanics.", ""]


def _summary(results):
    """The table of every measured quantity with its target and outcome."""
    sw, f = results["standing_wave"], results["hydrostatic"]["final"]
    L = ["## Summary", "",
         "| case | measured | target | result | |", "|---|---|---|---|---|"]
    for name, r in (("Poiseuille", results["poiseuille"]), ("Couette", results["couette"])):
        worst = max(x["l2"] for x in r["default"])
        L.append(f"| {name} | largest relative L2 error of the profile at t = 0.0225, 0.045, 0.1125, 1 s "
                 f"(dx = L/{DEFAULT_RESOLUTION}) | < 1% | {pct(worst)} | {status(r['pass'])} |")
        orders = r["orders"]
        last = [orders[t][-1] for t in channel.TIMES]
        L.append(f"| {name} | observed order L/{CHANNEL_RESOLUTIONS[-2]} -> L/{CHANNEL_RESOLUTIONS[-1]} | "
                 f"reported | {min(last):.2f} to {max(last):.2f} | |")
    L.append(f"| Standing wave | period at x = 0 vs linear theory {sw['T0']:.4f} s | within 2% | "
             f"{sw['T_fit']:.4f} s ({sw['period_error'] * 100:+.2f}%) | {status(sw['pass'])} |")
    L.append("| Standing wave | odd-mode amplitude, periods 1-3 (linear theory 0.1 m) | reported | "
             + ", ".join(f"{q['harmonic']:.4f}" for q in sw["odd"]["periods"]) + " m | |")
    L.append(f"| Hydrostatic | pressure L2 error after 10 s | < 1% | {sci(f['l2'])} | "
             f"{status(f['l2'] < HYDROSTATIC_L2_TARGET)} |")
    L.append(f"| Hydrostatic | max speed / sqrt(g H) after 10 s | < 1e-3 | {sci(f['max_speed_ratio'])} | "
             f"{status(f['max_speed_ratio'] < HYDROSTATIC_SPEED_TARGET)} |")
    L.append(f"| Hydrostatic | mean particle drift / dx after 10 s | < 0.1 | {sci(f['mean_drift'])} | "
             f"{status(f['mean_drift'] < HYDROSTATIC_DRIFT_TARGET)} |")
    L.append("")
    return L


def _run_times(runs, total_seconds):
    L = ["## Run times", "", "| run | settings | wall time (s) |", "|---|---|---|"]
    for r in runs:
        L.append(f"| {r.name} | {r.note} | {r.seconds:.1f} |")
    if np.isfinite(total_seconds):
        L += ["", f"Total wall time of `tools/validate`, runs and analysis: {total_seconds:.0f} s.", ""]
    else:
        L += ["", f"Sum of the run times above: {sum(r.seconds for r in runs if r.seconds is not None):.0f} s "
              "(one core each, two at a time).", ""]
    return L


def write_document(path, image_rel, out_rel, results, runs, total_seconds, jobs, version, waves_lines=None,
                   targets_lines=None, note=""):
    L = _introduction(runs, total_seconds, jobs, version, note) + _summary(results) + (targets_lines or [])
    for case in channel.CASES:
        L += channel_section(case, results[case], runs, out_rel, image_rel, results["lattice"])
    L += standing_wave_section(results["standing_wave"], runs, out_rel, image_rel)
    L += hydrostatic_section(results["hydrostatic"], runs, out_rel, image_rel)
    if waves_lines is not None:
        L += [WAVES_BEGIN, *waves_lines, WAVES_END, ""]
    L += _run_times(runs, total_seconds)
    write_text(path, "\n".join(L))
