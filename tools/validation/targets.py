"""The targets of the ISPH-core issue (walls that push back, a PPE that keeps volume, smooth pressure), each measured
on the validation runs (tools/validation/runs.py) and listed in one table of docs/validation.md, with the value the
review measured before the change beside today's. Targets that need the three-scheme dam-break comparison are read
from the `isph compare` output when one is given (docs/compare.md)."""
import os
import sys

import numpy as np
from scipy.spatial import cKDTree

from . import isph_io, runs, shifting, standing_wave

G = 9.81

# The frames' fluid particles deeper behind a wall face than this many dx count as through the wall (the target).
PENETRATION_TARGET = 0.1
KERNEL_SUM_TARGET = 0.005     # interior kernel-sum drift over the 10 s standing wave
AREA_TARGET = 0.005           # fluid area change, bore and violent sloshing, shifting on
COLLISION_TARGET = 1e-3       # collision pairs per fluid particle and step, dam break
HYDROSTATIC_TARGET = 0.002    # L2 against rho g (eta - y), 2D
CHANNEL_TARGET = 0.005        # channel flows with the default kernel (Wendland C2)
PERIOD_TARGET = 0.005         # standing wave period against second-order theory, 10 periods
DECAY_FACTOR = 2.0            # decay rate within this factor of 2 nu k^2
WAVEMAKER_TARGET = 0.03       # wave height at 2, 3, 4 wavelengths against the Biesel target H
NOISE_TARGET = 0.3            # ISPH / WCSPH temporal noise at every dam-break probe
IMPACT_TARGET = 0.10          # first-impact peak at p1 between dx and dx/2, and between dt and dt/2
FALL_TARGET = 0.01            # first column beside a wall falls at g within 1%
SOLITARY_CREST_TARGET, SOLITARY_WIDTH_TARGET = 0.02, 0.05
RUNUP_TARGET = 0.05   # the issue's: the maximum runup within 5% between dx = 10 and 5 mm
IMPACT_WINDOW = 0.05          # s after the wetting of p1: the surge tongue wets the probe before the flow turns
                              # up the wall (a window of 20 ms, isph compare's, can end before the rise)


def _frames(directory, fields):
    for path in isph_io.frame_files(directory):
        yield isph_io.raw_frame(path, fields)[0]


def wall_penetration(directory):
    """The deepest any fluid centre gets behind a wall face over the run, in dx (negative: it stays in front).
    The face of a wall particle w lies dx/2 along its outward normal n_w (the wall layers start dx/2 behind the
    geometry's face): for each fluid particle, its nearest wall particle gives the signed distance
    (x - x_w) . n_w - dx/2 to the face, the frame's own wall positions and normals (moving walls included)."""
    dx = isph_io.config_number(directory, "particle_spacing")
    worst = -np.inf
    for f in _frames(directory, ["position", "kind", "wall_normal"]):
        kind = np.asarray(f["kind"])
        wall = np.flatnonzero((kind == 1) | (kind == 2))
        fluid = kind == 0
        if wall.size == 0 or not fluid.any():
            continue
        x = np.asarray(f["position"])
        n = np.asarray(f["wall_normal"])[wall]
        _, k = cKDTree(x[wall]).query(x[fluid])
        d = np.einsum("ij,ij->i", x[fluid] - x[wall][k], n[k]) - 0.5 * dx
        has_normal = np.linalg.norm(n[k], axis=1) > 0.5
        if has_normal.any():
            worst = max(worst, float(-d[has_normal].min() / dx))
    return worst


def collision_rate(directory):
    """Collision pairs (log.csv n_collisions) per fluid particle and step, over the run."""
    log = isph_io.log(directory)
    return float(np.sum(log["n_collisions"]) / np.sum(log["n_fluid"]))


def kernel_sum_drift(directory):
    """Relative change of the interior mean kernel sum from the first frame to the last (tools/validation/shifting.py
    concentration: fluid particles with no free-surface particle in their support)."""
    first, last = shifting.order_measures(directory, 0), shifting.order_measures(directory, -1)
    return {"first": first["C_mean"], "last": last["C_mean"], "drift": last["C_mean"] / first["C_mean"] - 1.0,
            "time": last["time"]}


def standing_wave_long(directory, periods=10):
    """Period (at the wall gauge and of the odd mode) and the odd mode's decay rate over `periods` periods."""
    t, e = standing_wave.gauge_signal(directory)
    g = isph_io.gauges(directory)
    odd = 0.5 * (g["x0"] - g["x1"])
    T2 = standing_wave.second_order_period()
    span = t <= periods * T2 + 1e-12
    T_wall = standing_wave.fitted_period(t[span], e[span])
    T_odd = standing_wave.fitted_period(t[span], odd[span])
    gamma = standing_wave.decay_rate(t[span], odd[span], T_odd)
    te, energy = standing_wave.wave_energy(directory)
    in_span = te <= periods * T2 + 1e-12
    return {"gamma_energy": standing_wave.energy_decay_rate(te[in_span], energy[in_span]),
            "energy_start": float(energy[0]), "energy_end": float(energy[in_span][-1]),
            "T2": T2, "T_wall": T_wall, "T_odd": T_odd, "wall_error": T_wall / T2 - 1.0, "odd_error": T_odd / T2 - 1.0,
            "gamma": gamma, "gamma_viscous": 2.0 * standing_wave.NU * standing_wave.K ** 2, "end": float(t[-1])}


def first_impact(directory, probe="p1"):
    """Peak, its time and the impulse of the wetting impact at `probe` (tools/compare_metrics.py: the window of
    IMPACT_WINDOW seconds from the probe's wetting), and the run's mean dt."""
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    import compare_metrics
    pr = isph_io.probes(directory)
    t, p = np.asarray(pr["time"]), np.asarray(pr[probe])
    rho = isph_io.config_number(directory, "fluid.density", 1000.0)
    height = 0.3   # the dam-break column of cases/dam_break.yaml (m)
    wet = compare_metrics.wetting_time(t, p, rho * G * height)
    if wet is None:
        raise ValueError(f"{directory}: probe {probe} is never wetted (the run ends at t = {t[-1]:.3f} s)")
    scores = compare_metrics.impact_scores(t, p, (wet, wet + IMPACT_WINDOW))
    log = isph_io.log(directory)
    return {"peak": scores["peak_pa"], "peak_time": scores["peak_time_s"], "impulse": scores["impulse_pa_s"],
            "wet": wet, "mean_dt": float(np.mean(log["dt"])),
            "dx": isph_io.config_number(directory, "particle_spacing")}


def fall_beside_wall(directory, face=0.0):
    """Mean vertical velocity of the column next to the wall (centres within dx of the face) over -g t, last frame."""
    dx = isph_io.config_number(directory, "particle_spacing")
    f = isph_io.load_frame(isph_io.frame_files(directory)[-1], ("position", "velocity", "kind"))
    fluid = f["kind"] == 0
    x, v = f["position"][fluid], f["velocity"][fluid]
    first = x[:, 0] < face + dx
    t = f["time"]
    return {"first": float(np.mean(v[first, 1]) / (-G * t)), "others": float(np.mean(v[~first, 1]) / (-G * t)),
            "time": t}


def compare_noise(compare_dir):
    """ISPH / WCSPH temporal noise per probe from an `isph compare` metrics.json, or None; with the round-off
    members' comparisons too where they exist (compare_dir/r<k>/metrics.json: tools/compare.py on an ISPH run with
    pressure_solver.rtol from runs.rtol_args(k) and the same WCSPH run), a list of the ratios, the run's first."""
    if not compare_dir:
        return None
    found = []
    # the members' comparisons are in subdirectories r1, r2, ... (docs/compare.md)
    for sub in [""] + [m.rsplit("_", 1)[1] for m in runs.member_names("isph")]:
        m = isph_io.optional_json(os.path.join(compare_dir, sub), "metrics.json")
        if m is None:
            continue
        by_scheme = m.get("runs", m)
        isph, wcsph = by_scheme["isph"]["temporal_noise"], by_scheme["wcsph"]["temporal_noise"]
        found.append({k: isph[k] / wcsph[k] for k in isph})
    return found or None


def analyse(out, results, wave_results, compare_dir=None, ensemble=None):
    d = lambda name: os.path.join(out, name)  # noqa: E731
    r = {"fall": fall_beside_wall(d("fall_beside_wall")),
         "penetration": {name: wall_penetration(d(name))
                         for name in ("solitary_slope", "wavemaker", "sloshing", "sloshing_violent", "bore",
                                      "dam_break_impact", "dam_break_impact_fine")},
         "kernel_sum": kernel_sum_drift(d("standing_wave_long")),
         "area": {"bore": shifting.occupied_area_growth(d("bore")),
                  "sloshing_violent": shifting.occupied_area_growth(d("sloshing_violent"))},
         "bulk": {name: kernel_sum_drift(d(name)) for name in ("bore", "sloshing_violent")},
         "collisions": {name: collision_rate(d(name)) for name in ("dam_break_impact", "dam_break_impact_fine")},
         "hydrostatic": results["hydrostatic"]["final"]["l2"],
         "channel": {case: max(e["l2"] for e in results[case]["wendland"]) for case in ("poiseuille", "couette")},
         "standing": [standing_wave_long(m) for m in runs.member_directories(out, "standing_wave_long")],
         "wavemaker": {name: [m["gauges"][name]["H_error"] for m in wave_results["members"]["wavemaker"]]
                       for name in wave_results["wavemaker"]["gauges"]},
         "solitary": wave_results["solitary_slope"],
         "solitary_fine": wave_results["solitary_slope_fine"],
         "impact": {name: first_impact(d(name))
                    for name in ("dam_break_impact", "dam_break_impact_fine", "dam_break_impact_dt_half")},
         "noise": compare_noise(compare_dir),
         "ensemble": ensemble}
    return r


def _met(ok):
    return "**met**" if ok else "not met"


def section(r):
    """The table of the ISPH-core targets: today's value, the value the review measured before, met or not."""
    pen = r["penetration"]
    worst_pen = max(pen.values())
    ks = r["kernel_sum"]
    st = r["standing"]   # the run and its round-off members
    st_mean = {q: float(np.mean([m[q] for m in st])) for q in ("wall_error", "odd_error", "gamma")}
    nu_k2 = st[0]["gamma_viscous"]
    im = r["impact"]
    base, fine, half = im["dam_break_impact"], im["dam_break_impact_fine"], im["dam_break_impact_dt_half"]
    dx_change = fine["peak"] / base["peak"] - 1.0
    dt_change = half["peak"] / base["peak"] - 1.0
    so, so_fine = r["solitary"], r["solitary_fine"]
    runup_change = so_fine["wet_R_over_d"] / so["wet_R_over_d"] - 1.0
    excursion_change = so_fine["wet_excursion_over_d"] / so["wet_excursion_over_d"] - 1.0
    crest_error = so["crest_height"] / so["H"] - 1.0
    width_error = so["width"] / so["width_theory"] - 1.0
    wm = r["wavemaker"]   # per gauge, the run's and its round-off members' height errors
    wm_mean = {name: float(np.mean(v)) for name, v in wm.items()}
    pct = lambda v: f"{100 * v:+.1f}%"  # noqa: E731
    col = r["collisions"]
    L = ["## Targets of the ISPH-core issue", "",
         "Each target of the issue, measured on the runs of this page (the runs `fall_beside_wall`, "
         "`standing_wave_long` and `dam_break_impact*` are listed in [Run times](#run-times)), with the value the "
         "review measured before the change. \"Met\" is decided by the number in this row alone. Where a run "
         "was repeated with its PPE tolerance 1.5% and 3% looser (round-off members, tools/validation/runs.py) "
         "the row gives the mean and, in brackets, the run's and the members' values; the mean decides.", "",
         "| quantity | before | now | target | |", "|---|---|---|---|---|",
         f"| inviscid fall beside a vertical wall, first column (t = {r['fall']['time']:.2f} s) | 0.76 g | "
         f"{r['fall']['first']:.4f} g (other columns {r['fall']['others']:.4f} g) | g within 1% | "
         f"{_met(abs(r['fall']['first'] - 1) < FALL_TARGET)} |",
         "| deepest fluid centre behind a wall face (beach, wavemaker, sloshing, violent sloshing, bore, dam break "
         "at 5 and 2.5 mm), dx | up to 0.97 | " + ", ".join(f"{v:+.3f}" for v in pen.values())
         + f" | none deeper than {PENETRATION_TARGET} | {_met(worst_pen <= PENETRATION_TARGET)} |",
         f"| interior kernel sum, standing wave, 0 to {ks['time']:.1f} s | +1.9% drift | {ks['first']:.4f} -> "
         f"{ks['last']:.4f} ({100 * ks['drift']:+.2f}%) | within +-0.5% | "
         f"{_met(abs(ks['drift']) <= KERNEL_SUM_TARGET)} |",
         f"| fluid area change, bore and violent sloshing, shifting on: 2 dx cells holding fluid (mean over 64 grid "
         f"offsets); beside it the interior mean kernel sum (the bulk's volume, not the target's measure) | +8%, +28% "
         f"| {100 * (r['area']['bore'] - 1):+.1f}%, {100 * (r['area']['sloshing_violent'] - 1):+.1f}% (kernel sum "
         f"{100 * r['bulk']['bore']['drift']:+.2f}%, {100 * r['bulk']['sloshing_violent']['drift']:+.2f}%) | "
         f"within 0.5% | {_met(max(abs(v - 1) for v in r['area'].values()) <= AREA_TARGET)} |",
         f"| collisions per fluid particle and step, dam break to 0.6 s (dx = 5, 2.5 mm) | 10-15% of particles | "
         f"{100 * col['dam_break_impact']:.3f}%, {100 * col['dam_break_impact_fine']:.3f}% | below 0.1% | "
         f"{_met(max(col.values()) < COLLISION_TARGET)} |",
         f"| hydrostatic L2 vs rho g (eta - y), dx = 5 mm, 2D, 10 s | 0.87% | {r['hydrostatic']:.1e} | "
         f"below 0.2% | {_met(r['hydrostatic'] < HYDROSTATIC_TARGET)} |",
         "| hydrostatic, 3D | 4.3% | the ctest `hydrostatic_3d_isph` (dx = 0.05 m) asserts below 0.2% | below 0.2% "
         "| see the ctest |",
         f"| channel flows with the default kernel (Wendland C2), largest L2 at L/40: Poiseuille, Couette | 4.05% | "
         f"{100 * r['channel']['poiseuille']:.2f}%, {100 * r['channel']['couette']:.2f}% | below 0.5% | "
         f"{_met(max(r['channel'].values()) < CHANNEL_TARGET)} |",
         f"| standing wave, period over 10 periods vs second order ({st[0]['T2']:.4f} s): wall gauge; odd mode | "
         f"+1.07% (vs linear) | {runs.mean_and_values([m['wall_error'] for m in st], lambda v: f'{100 * v:+.2f}%')}; "
         f"{runs.mean_and_values([m['odd_error'] for m in st], lambda v: f'{100 * v:+.2f}%')} | within 0.5% | "
         f"{_met(max(abs(st_mean['wall_error']), abs(st_mean['odd_error'])) <= PERIOD_TARGET)} |",
         f"| standing wave, odd-mode decay rate over 10 periods (1/s; < 0 is growth); beside it the rate from the "
         f"wave energy, -(1/2) d ln E / dt | 8.8e-4 | "
         f"{runs.mean_and_values([m['gamma'] for m in st], lambda v: f'{v:+.2e}')}; from the energy "
         f"{runs.mean_and_values([m['gamma_energy'] for m in st], lambda v: f'{v:+.2e}')} "
         f"| within 2x of 2 nu k^2 = {nu_k2:.1e} | "
         f"{_met(nu_k2 / DECAY_FACTOR <= st_mean['gamma'] <= DECAY_FACTOR * nu_k2)} |",
         "| wavemaker H at 2, 3, 4 wavelengths vs the Biesel target | -16, -22, -28% | "
         + "; ".join(f"{name} {runs.mean_and_values(v, pct)}" for name, v in wm.items())
         + f" | within 3% at all three | {_met(max(abs(v) for v in wm_mean.values()) <= WAVEMAKER_TARGET)} |",
         f"| solitary wave on 1:19.85, H/d = 0.1: crest at the shape gauge, width at half height | -2.4%, -14% | "
         f"{100 * crest_error:+.1f}%, {100 * width_error:+.1f}% | within 2% and 5% | "
         f"{_met(abs(crest_error) <= SOLITARY_CREST_TARGET and abs(width_error) <= SOLITARY_WIDTH_TARGET)} |",
         f"| solitary wave runup converged between two resolutions, interpolated wet line: max R/d above still "
         f"water at dx = 10, 5 mm (the excursion above each run's resting shoreline) | not measured | "
         f"{so['wet_R_over_d']:.3f}, {so_fine['wet_R_over_d']:.3f} ({100 * runup_change:+.1f}%; excursion "
         f"{so['wet_excursion_over_d']:.3f}, {so_fine['wet_excursion_over_d']:.3f}, {100 * excursion_change:+.1f}%) | "
         f"within 5% | {_met(abs(runup_change) <= RUNUP_TARGET)} |"]
    if r["noise"] is not None:
        members = r["noise"]   # the run's ratios per probe, then its round-off members'
        mean = {k: float(np.mean([m[k] for m in members])) for k in members[0]}
        L.append("| dam-break wall probes, temporal pressure noise ISPH / WCSPH (docs/compare.md) | 0.5-2.7x | "
                 + ", ".join(f"{k} {runs.mean_and_values([m[k] for m in members], lambda v: f'{v:.2f}')}" for k in mean)
                 + f" | at most {NOISE_TARGET} at every probe | {_met(max(mean.values()) <= NOISE_TARGET)} |")
    else:
        L.append("| dam-break wall probes, temporal pressure noise ISPH / WCSPH | 0.5-2.7x | see docs/compare.md | "
                 "at most 0.3 at every probe | see docs/compare.md |")
    ens = r.get("ensemble")
    if ens:
        # The means of the ensembles decide (single runs scatter by about 40%); met if both changes of the means are
        # within the target, whatever their standing errors (stated beside them).
        st = ens["settings"]
        m = {k: st[k]["peak"]["mean"] / 1e3 for k in ("dx5", "dx2.5", "dt_half")}
        cdx, cdt = ens["dx"]["peak"], ens["dt"]["peak"]
        L += [f"| dam-break first-impact peak at p1, mean of {st['dx5']['peak']['n']}, {st['dx2.5']['peak']['n']} and "
              f"{st['dt_half']['peak']['n']} runs (`tools/impact_ensemble`): dx = 5 -> 2.5 mm, dt -> dt/2 | "
              f"single-step peak | {m['dx5']:.1f} -> {m['dx2.5']:.1f} kPa ({100 * cdx['change']:+.0f}% +- "
              f"{100 * cdx['se']:.0f}%); {m['dx5']:.1f} -> {m['dt_half']:.1f} kPa ({100 * cdt['change']:+.0f}% +- "
              f"{100 * cdt['se']:.0f}%) | within 10% both | "
              f"{_met(abs(cdx['change']) <= IMPACT_TARGET and abs(cdt['change']) <= IMPACT_TARGET)} |", ""]
    else:
        L += [f"| dam-break first-impact peak at p1 (single runs): dx = 5 -> 2.5 mm, dt -> dt/2 | single-step peak | "
              f"{base['peak'] / 1e3:.1f} -> {fine['peak'] / 1e3:.1f} kPa ({100 * dx_change:+.0f}%); "
              f"{base['peak'] / 1e3:.1f} -> {half['peak'] / 1e3:.1f} kPa ({100 * dt_change:+.0f}%) | within 10% both | "
              f"{_met(abs(dx_change) <= IMPACT_TARGET and abs(dt_change) <= IMPACT_TARGET)} |", ""]
    if ens:
        from . import impact_ensemble  # here, not at the top: impact_ensemble imports this module
        L += ["The first-impact ensembles (`tools/impact_ensemble`, tools/validation/impact_ensemble.py: the members "
              "of a setting differ only in the PPE tolerance, pressure_solver.rtol = 1e-8 (1 + 0.015 k); each "
              "scored as below, over the 50 ms after p1 is wetted):", ""]
        L += impact_ensemble.table(ens) + [""]
    L += ["Dam-break first impact at p1 in the single runs of this page (the 50 ms after the probe is wetted, scored "
          "by `tools/compare_metrics.py`):", "",
          "| run | dx (mm) | mean dt (s) | wetted at (s) | peak (kPa) | peak at (s) | impulse (Pa s) |",
          "|---|---|---|---|---|---|---|"]
    for name, v in im.items():
        L.append(f"| {name} | {1e3 * v['dx']:.1f} | {v['mean_dt']:.2e} | {v['wet']:.4f} | {v['peak'] / 1e3:.2f} | "
                 f"{v['peak_time']:.4f} | {v['impulse']:.1f} |")
    L.append("")
    return L
