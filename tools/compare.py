#!/usr/bin/python3
"""Compare the pressure of isph runs (typically ISPH, WCSPH and Riemann-SPH on the same case): metrics and plots.

  /usr/bin/python3 tools/compare.py RUN [RUN ...] --out DIR [--labels isph wcsph riemann] [--cutoff HZ]
                                    [--impact-duration S] [--depth H] [--rest] [--times 0.2 0.4 0.6]

Writes DIR/metrics.json (keyed by label) and prints a table; with matplotlib also DIR/pressure_probes.png and
DIR/pressure_field_<t>.png. The metrics (defined with formulas in docs/compare.md and in tools/compare_metrics.py),
per run:

  temporal_noise[probe]  RMS over the common noise window of the pressure minus its zero-phase Butterworth low-pass
                         at `cutoff` (default 2 sqrt(g/H) Hz), all runs resampled to one rate, impacts left out,
                         divided by rho g H
  impacts[probe]         peak, rise time and impulse of the impact that wets a probe dry at the start
  spatial_noise          RMS over the fluid particles farther than 2h from the free surface and the walls of the
                         residual against a linear least-squares fit over the kernel support, divided by rho g H,
                         averaged over frames
  hydrostatic_l2         for a case at rest (--rest, or max speed below 1% of sqrt(g H) at the end): relative L2
                         error of the last frame's pressure against rho g (H - y)
  wall_seconds, steps, mean_dt   from summary.json

H is the initial fluid height (--depth, default: from the first frame, top fluid particle + dx/2). Every run is
measured by this same code. Needs numpy, scipy, h5py and PyYAML; matplotlib only for the plots.
"""
import argparse
import glob
import json
import os

import numpy as np

# tools/ is this script's directory, so its modules import directly.
import compare_metrics
import report_helpers
from validation import energy, isph_io

G = compare_metrics.G
# The default cut-off, in units of the gravity rate sqrt(g/H): periods shorter than half the gravity time scale
# sqrt(H/g) are not part of the gravity-driven flow at a wall outside impacts (docs/compare.md#metrics).
CUTOFF_PER_GRAVITY_RATE = 2.0
# The default impact window (s) after a probe is wetted (docs/compare.md#metrics).
IMPACT_DURATION = 0.02


def case_constants(directory):
    """rho, dx and the smoothing length h of a run, from its config.yaml."""
    rho = isph_io.config_number(directory, "fluid.density", 1000.0)
    dx = isph_io.config_number(directory, "particle_spacing")
    return rho, dx, isph_io.config_number(directory, "kernel.h_over_dx", 1.3) * dx


def run_metrics(directory, depth, rho, h, rest):
    """The metrics of one run that need no other run: cost, spatial noise, hydrostatic error."""
    summary = isph_io.summary(directory)
    scale = rho * G * depth
    metrics = {"scheme": summary.get("scheme"), "wall_seconds": summary["wall_seconds"], "steps": summary["steps"],
               "mean_dt": summary["sim_time"] / max(summary["steps"], 1)}
    # The fluid's mechanical energy (log.csv): how much each scheme dissipates, and whether one creates any.
    metrics["energy"] = energy.energy_budget(directory)
    files = isph_io.frame_files(directory)
    metrics["spatial_noise"] = compare_metrics.spatial_noise(files, h, scale)
    fr = isph_io.load_frame(files[-1])
    fluid = fr["kind"] == 0
    speed = np.linalg.norm(fr["velocity"][fluid], axis=1).max()
    # "At rest": the flow has come to rest by the end, max speed below 1% of sqrt(g H).
    metrics["at_rest"] = bool(rest or speed < 0.01 * np.sqrt(G * depth))
    if metrics["at_rest"]:
        exact = rho * G * (depth - fr["position"][fluid, -1])
        p = fr["pressure"][fluid]
        metrics["hydrostatic_l2"] = float(np.sqrt(np.sum((p - exact) ** 2) / np.sum(exact ** 2)))
    return metrics


def measure(runs, labels, depth, rho, h, cutoff, impact_duration, rest):
    """metrics.json's content for the runs, and their probe series for the plot."""
    scale = rho * G * depth
    series = [compare_metrics.probe_series(run) for run in runs]
    temporal, common = compare_metrics.temporal_metrics(series, scale, cutoff, impact_duration)
    results = {}
    for label, run, noise in zip(labels, runs, temporal):
        results[label] = run_metrics(run, depth, rho, h, rest)
        results[label].update(noise)
    results["definitions"] = {
        "scale_pa": scale, "depth_m": depth, "cutoff_hz": cutoff,
        "filter": f"Butterworth low-pass of order {compare_metrics.FILTER_ORDER}, zero phase (scipy sosfiltfilt)",
        "impact_duration_s": impact_duration, **common, "see": "docs/compare.md"}
    return results, series


def plot_probes(plt, out, labels, series):
    """Pressure at every probe against time, the runs on one panel per probe."""
    names = list(series[0][1])
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.2 * len(names)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        for label, (t, probes) in zip(labels, series):
            ax.plot(t, probes[name], lw=0.8, label=label)
        ax.set_ylabel(f"{name} (Pa)")
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    report_helpers.save(fig, os.path.join(out, "pressure_probes.png"), dpi=100, bbox_inches=None)


def plot_fields(plt, out, labels, runs, time):
    """The fluid particles coloured by pressure in the frame nearest `time`, the runs one above the other on one
    colour scale (up to the 99th percentile of any run's pressure)."""
    frames = [isph_io.load_frame(isph_io.nearest_frame(run, time)) for run in runs]
    vmax = max(np.percentile(fr["pressure"][fr["kind"] == 0], 99) for fr in frames)
    # Show the walls up to a little above the highest fluid particle of any run, not the whole (lidded) tank.
    top = max(fr["position"][fr["kind"] == 0, 1].max() for fr in frames)
    bottom = min(fr["position"][:, 1].min() for fr in frames)
    width = np.ptp(np.concatenate([fr["position"][:, 0] for fr in frames]))
    height = top + 0.1 * (top - bottom) - bottom
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 1.0 + len(runs) * 8.0 * height / width), squeeze=False)
    for ax, label, fr in zip(axes[:, 0], labels, frames):
        fluid = fr["kind"] == 0
        x = fr["position"]
        ax.scatter(x[~fluid, 0], x[~fluid, 1], s=0.3, c="0.6", linewidths=0)
        im = ax.scatter(x[fluid, 0], x[fluid, 1], s=0.8, c=fr["pressure"][fluid], cmap="viridis", vmin=0,
                        vmax=vmax, linewidths=0)
        ax.set_aspect("equal")
        ax.set_ylim(bottom, bottom + height)
        ax.set_title(f"{label}, t = {fr['time']:.2f} s", fontsize=9)
    fig.colorbar(im, ax=axes[:, 0].tolist(), label="pressure (Pa)")
    report_helpers.save(fig, os.path.join(out, f"pressure_field_{time:g}.png"), dpi=100)


def plot(out, labels, series, runs, times):
    try:
        plt = report_helpers.pyplot()
    except ImportError:
        print("compare.py: matplotlib is not installed (Debian package python3-matplotlib): plots skipped, "
              "metrics written")
        return
    plot_probes(plt, out, labels, series)
    # Field plots of an earlier comparison in the same directory would be mistaken for this one's.
    for stale in glob.glob(os.path.join(out, "pressure_field_*.png")):
        os.remove(stale)
    for time in times:
        plot_fields(plt, out, labels, runs, time)


def print_table(results, labels):
    print(f"{'metric':32s}" + "".join(f"{l:>16s}" for l in labels))
    for name in results[labels[0]]["temporal_noise"]:
        print(f"{'temporal noise ' + name:32s}" + "".join(f"{results[l]['temporal_noise'][name]:16.3e}" for l in labels))
    for name in results[labels[0]]["impacts"]:
        impacts = [results[l]["impacts"][name] for l in labels]
        if not any(impacts):
            continue
        print(f"{'impacts ' + name + ' (count)':32s}" + "".join(f"{len(i):16d}" for i in impacts))
        for key, text in (("peak_pa", "peak (Pa)"), ("rise_time_s", "rise time (s)"), ("impulse_pa_s", "impulse (Pa s)")):
            row = [i[0][key] if i else float("nan") for i in impacts]
            print(f"{'first impact ' + name + ' ' + text:32s}" + "".join(f"{v:16.4g}" for v in row))
    at_rest = all(results[l]["at_rest"] for l in labels)
    for key in ["spatial_noise"] + (["hydrostatic_l2"] if at_rest else []) + ["wall_seconds", "steps", "mean_dt"]:
        print(f"{key.replace('_', ' '):32s}" + "".join(f"{results[l][key]:16.4g}" for l in labels))
    if all(results[l]["energy"] for l in labels):
        for key, text in (("start_j", "energy at the start (J)"), ("end_j", "energy at the end (J)"),
                          ("max_excess_j", "energy, largest excess (J)")):
            print(f"{text:32s}" + "".join(f"{results[l]['energy'][key]:16.4g}" for l in labels))


def fluid_depth(run, dx):
    """The initial fluid height: vertical extent of the first frame's fluid particles plus dx."""
    first = isph_io.load_frame(isph_io.frame_files(run)[0])
    y = first["position"][first["kind"] == 0, -1]
    return float(y.max() - y.min() + dx)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True)
    parser.add_argument("--labels", nargs="+", default=None)
    parser.add_argument("--cutoff", type=float, default=None,
                        help=f"low-pass cut-off (Hz); default {CUTOFF_PER_GRAVITY_RATE:g} sqrt(g/H)")
    parser.add_argument("--impact-duration", type=float, default=IMPACT_DURATION,
                        help="impact window after a probe is wetted (s)")
    parser.add_argument("--depth", type=float, default=None)
    parser.add_argument("--rest", action="store_true", help="the case is at rest: also report hydrostatic_l2")
    parser.add_argument("--times", type=float, nargs="*", default=None)
    args = parser.parse_args()
    labels = args.labels or [isph_io.summary(r)["scheme"] for r in args.runs]
    if len(labels) != len(args.runs):
        parser.error(f"{len(labels)} labels for {len(args.runs)} runs")
    os.makedirs(args.out, exist_ok=True)
    rho, dx, h = case_constants(args.runs[0])
    depth = args.depth if args.depth is not None else fluid_depth(args.runs[0], dx)
    cutoff = args.cutoff if args.cutoff is not None else CUTOFF_PER_GRAVITY_RATE * np.sqrt(G / depth)
    results, series = measure(args.runs, labels, depth, rho, h, cutoff, args.impact_duration, args.rest)
    with open(os.path.join(args.out, "metrics.json"), "w") as f:
        json.dump(results, f, indent=2)
    print_table(results, labels)
    times = args.times
    if times is None:
        end = isph_io.frame_times(args.runs[0])[-1]
        times = [round(end * f, 2) for f in (0.25, 0.5, 0.75)]
    plot(args.out, labels, series, args.runs, times)
    print(f"compare.py: wrote {args.out}/metrics.json")


if __name__ == "__main__":
    main()
