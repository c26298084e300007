#!/usr/bin/python3
"""Compare the pressure of two isph runs (typically ISPH and WCSPH on the same case): metrics and plots.

  /usr/bin/python3 tools/compare.py RUN_A RUN_B --out DIR [--labels isph wcsph] [--window 0.02]
                                    [--depth H] [--rest] [--times 0.2 0.4 0.6]

Writes DIR/metrics.json and prints a table; with matplotlib also DIR/pressure_probes.png and
DIR/pressure_field_<t>.png. The metrics (defined with formulas in docs/compare.md), per run:

  temporal_noise[probe]  RMS over time of (p - moving average of p over `window` seconds) / (rho g H)
  spatial_noise          RMS over fluid particles of (p_i - <p>_i) / (rho g H), <p>_i the Shepard average of the
                         fluid pressure around i, averaged over frames
  hydrostatic_l2         for a case at rest (--rest, or max speed below 1% of sqrt(g H) at the end): relative L2
                         error of the last frame's pressure against rho g (H - y)
  wall_seconds, steps, mean_dt   from summary.json

H is the initial fluid height (--depth, default: from the first frame, top fluid particle + dx/2). Both runs are
measured by this same code. Needs numpy, scipy, h5py and PyYAML; matplotlib only for the plots.
"""
import argparse
import glob
import json
import os

import numpy as np

# tools/ is this script's directory, so its packages import directly.
import report_helpers
from validation import isph_io, neighbours

G = 9.81


def case_constants(directory):
    """rho, dx and the smoothing length h of a run, from its config.yaml."""
    rho = isph_io.config_number(directory, "fluid.density", 1000.0)
    dx = isph_io.config_number(directory, "particle_spacing")
    return rho, dx, isph_io.config_number(directory, "kernel.h_over_dx", 1.3) * dx


def moving_average(t, p, window):
    """Centred moving average of p(t) over `window` seconds (samples need not be uniform)."""
    out = np.empty_like(p)
    lo = hi = 0
    csum = np.concatenate([[0.0], np.cumsum(p)])
    for k in range(len(t)):
        while t[lo] < t[k] - 0.5 * window:
            lo += 1
        while hi < len(t) and t[hi] <= t[k] + 0.5 * window:
            hi += 1
        out[k] = (csum[hi] - csum[lo]) / (hi - lo)
    return out


def temporal_noise(directory, scale, window):
    """Per probe, the RMS of p - (moving average of p) over the run, divided by `scale`; and the probe series
    (t, {probe: p}) for the plot."""
    probes = isph_io.probes(directory)
    t = probes.pop("time")
    # The sample at the start time is taken before any pressure was computed (ISPH starts from p = 0, WCSPH from
    # its initial density): it is not part of either scheme's signal.
    signal = t > t[0] if len(t) > 1 else np.ones(len(t), dtype=bool)
    t = t[signal]
    probes = {name: p[signal] for name, p in probes.items()}
    noise = {name: float(np.sqrt(np.mean((p - moving_average(t, p, window)) ** 2)) / scale)
             for name, p in probes.items()}
    return noise, (t, probes)


def spatial_noise(files, scale, h):
    """RMS over fluid particles of p - (Shepard average of p), divided by `scale`, averaged over the frames."""
    noise = []
    for path in files[1:]:  # frame 0 is the initial state, before any pressure was computed
        fr = isph_io.load_frame(path)
        fluid = fr["kind"] == 0
        x, p = fr["position"][fluid], fr["pressure"][fluid]
        noise.append(np.sqrt(np.mean((p - neighbours.shepard_average(x, p, h)) ** 2)) / scale)
    return float(np.mean(noise)) if noise else float("nan")


def run_metrics(directory, depth, rho, h, window, rest):
    summary = isph_io.summary(directory)
    scale = rho * G * depth
    metrics = {"scheme": summary.get("scheme"), "wall_seconds": summary["wall_seconds"], "steps": summary["steps"],
               "mean_dt": summary["sim_time"] / max(summary["steps"], 1)}
    metrics["temporal_noise"], series = temporal_noise(directory, scale, window)
    files = isph_io.frame_files(directory)
    metrics["spatial_noise"] = spatial_noise(files, scale, h)
    fr = isph_io.load_frame(files[-1])
    fluid = fr["kind"] == 0
    speed = np.linalg.norm(fr["velocity"][fluid], axis=1).max()
    # "At rest": the flow has come to rest by the end, max speed below 1% of sqrt(g H).
    metrics["at_rest"] = bool(rest or speed < 0.01 * np.sqrt(G * depth))
    if metrics["at_rest"]:
        exact = rho * G * (depth - fr["position"][fluid, -1])
        p = fr["pressure"][fluid]
        metrics["hydrostatic_l2"] = float(np.sqrt(np.sum((p - exact) ** 2) / np.sum(exact ** 2)))
    return metrics, series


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
    """The fluid particles coloured by pressure in the frame nearest `time`, the runs side by side on one colour
    scale (up to the 99th percentile of either run's pressure)."""
    fig, axes = plt.subplots(1, len(runs), figsize=(6.5 * len(runs), 3.2), squeeze=False)
    frames = [isph_io.load_frame(isph_io.nearest_frame(run, time)) for run in runs]
    vmax = max(np.percentile(fr["pressure"][fr["kind"] == 0], 99) for fr in frames)
    for ax, label, fr in zip(axes[0], labels, frames):
        fluid = fr["kind"] == 0
        x = fr["position"]
        ax.scatter(x[~fluid, 0], x[~fluid, 1], s=0.3, c="0.6", linewidths=0)
        im = ax.scatter(x[fluid, 0], x[fluid, 1], s=0.8, c=fr["pressure"][fluid], cmap="viridis", vmin=0,
                        vmax=vmax, linewidths=0)
        ax.set_aspect("equal")
        ax.set_title(f"{label}, t = {fr['time']:.2f} s")
    fig.colorbar(im, ax=axes[0].tolist(), label="pressure (Pa)")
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
    at_rest = all(results[l]["at_rest"] for l in labels)
    for key in ["spatial_noise"] + (["hydrostatic_l2"] if at_rest else []) + ["wall_seconds", "steps", "mean_dt"]:
        print(f"{key.replace('_', ' '):32s}" + "".join(f"{results[l][key]:16.4g}" for l in labels))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs=2)
    parser.add_argument("--out", required=True)
    parser.add_argument("--labels", nargs=2, default=None)
    parser.add_argument("--window", type=float, default=0.02)
    parser.add_argument("--depth", type=float, default=None)
    parser.add_argument("--rest", action="store_true", help="the case is at rest: also report hydrostatic_l2")
    parser.add_argument("--times", type=float, nargs="*", default=None)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rho, dx, h = case_constants(args.runs[0])
    labels = args.labels or [isph_io.summary(r)["scheme"] for r in args.runs]
    depth = args.depth
    if depth is None:
        first = isph_io.load_frame(isph_io.frame_files(args.runs[0])[0])
        y = first["position"][first["kind"] == 0, -1]
        depth = float(y.max() - y.min() + dx)
    results, series = {}, []
    for label, run in zip(labels, args.runs):
        metrics, s = run_metrics(run, depth, rho, h, args.window, args.rest)
        results[label] = metrics
        series.append(s)
    results["definitions"] = {"scale_pa": rho * G * depth, "depth_m": depth, "window_s": args.window,
                              "see": "docs/compare.md"}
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
