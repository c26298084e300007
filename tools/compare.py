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
measured by this same code. Needs numpy and h5py; matplotlib only for the plots.
"""
import argparse
import csv
import glob
import json
import os
import sys

import h5py
import numpy as np

G = 9.81


def read_frames(directory):
    files = sorted(glob.glob(os.path.join(directory, "frames", "frame_*.h5")))
    if not files:
        sys.exit(f"compare.py: no frames in {directory}/frames")
    return files


def load_frame(path):
    with h5py.File(path, "r") as f:
        return {k: f[k][:] for k in ("position", "pressure", "kind", "density")} | {"time": float(f.attrs["time"])}


def read_config(directory):
    """The few scalars compare.py needs from config.yaml (a flat scan; PyYAML is not a dependency)."""
    values = {}
    section = None
    with open(os.path.join(directory, "config.yaml")) as f:
        for line in f:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            indent = len(line) - len(line.lstrip())
            key, _, value = line.strip().partition(":")
            value = value.strip()
            if indent == 0:
                section = key if not value else None
                if value:
                    values[key] = value
            elif section and indent == 2 and value:
                values[f"{section}.{key}"] = value
    return values


def kernel_wendland(r, h, dim):
    q = r / h
    norm = 7.0 / (4.0 * np.pi * h * h) if dim == 2 else 21.0 / (16.0 * np.pi * h ** 3)
    return np.where(q < 2.0, norm * (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0), 0.0)


def shepard_average(x, p, h):
    """Shepard (normalised kernel) average of p around every point, Wendland C2 of smoothing length h, found with
    a cell list of cell size 2h (O(N))."""
    dim = x.shape[1]
    radius = 2.0 * h
    cells = np.floor((x - x.min(axis=0)) / radius).astype(np.int64)
    keys = [tuple(c) for c in cells]
    buckets = {}
    for i, k in enumerate(keys):
        buckets.setdefault(k, []).append(i)
    buckets = {k: np.array(v) for k, v in buckets.items()}
    offsets = np.array(np.meshgrid(*[[-1, 0, 1]] * dim)).reshape(dim, -1).T
    num = np.zeros(len(p))
    den = np.zeros(len(p))
    for k, members in buckets.items():
        neighbours = [buckets.get(tuple(np.array(k) + o)) for o in offsets]
        neighbours = np.concatenate([n for n in neighbours if n is not None])
        d = np.linalg.norm(x[members][:, None, :] - x[neighbours][None, :, :], axis=2)
        w = kernel_wendland(d, h, dim)
        num[members] = w @ p[neighbours]
        den[members] = w.sum(axis=1)
    return num / den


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


def run_metrics(directory, depth, rho, h, window, rest):
    summary = json.load(open(os.path.join(directory, "summary.json")))
    scale = rho * G * depth
    metrics = {"scheme": summary.get("scheme"), "wall_seconds": summary["wall_seconds"], "steps": summary["steps"],
               "mean_dt": summary["sim_time"] / max(summary["steps"], 1)}
    with open(os.path.join(directory, "probes.csv")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    # The sample at the start time is taken before any pressure was computed (ISPH starts from p = 0, WCSPH from
    # its initial density): it is not part of either scheme's signal.
    data = data[data[:, 0] > data[0, 0]] if len(data) > 1 else data
    t = data[:, 0]
    metrics["temporal_noise"] = {}
    for k, name in enumerate(header[1:], start=1):
        p = data[:, k]
        metrics["temporal_noise"][name] = float(np.sqrt(np.mean((p - moving_average(t, p, window)) ** 2)) / scale)
    noise = []
    files = read_frames(directory)
    for path in files[1:]:  # frame 0 is the initial state, before any pressure was computed
        fr = load_frame(path)
        fluid = fr["kind"] == 0
        x, p = fr["position"][fluid], fr["pressure"][fluid]
        noise.append(np.sqrt(np.mean((p - shepard_average(x, p, h)) ** 2)) / scale)
    metrics["spatial_noise"] = float(np.mean(noise)) if noise else float("nan")
    fr = load_frame(files[-1])
    with h5py.File(files[-1], "r") as f:
        speed = np.linalg.norm(f["velocity"][:][f["kind"][:] == 0], axis=1).max()
    # "At rest": the flow has come to rest by the end, max speed below 1% of sqrt(g H).
    metrics["at_rest"] = bool(rest or speed < 0.01 * np.sqrt(G * depth))
    if metrics["at_rest"]:
        fluid = fr["kind"] == 0
        exact = rho * G * (depth - fr["position"][fluid, -1])
        p = fr["pressure"][fluid]
        metrics["hydrostatic_l2"] = float(np.sqrt(np.sum((p - exact) ** 2) / np.sum(exact ** 2)))
    return metrics, (t, data, header)


def plot(out, labels, series, runs, times):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("compare.py: matplotlib is not installed (Debian package python3-matplotlib): plots skipped, "
              "metrics written")
        return
    header = series[0][2]
    n = len(header) - 1
    fig, axes = plt.subplots(n, 1, figsize=(8, 2.2 * n), sharex=True, squeeze=False)
    for k in range(n):
        ax = axes[k, 0]
        for label, (t, data, _) in zip(labels, series):
            ax.plot(t, data[:, k + 1], lw=0.8, label=label)
        ax.set_ylabel(f"{header[k + 1]} (Pa)")
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pressure_probes.png"), dpi=100)
    plt.close(fig)
    # Field plots of an earlier comparison in the same directory would be mistaken for this one's.
    for stale in glob.glob(os.path.join(out, "pressure_field_*.png")):
        os.remove(stale)
    for time in times:
        fig, axes = plt.subplots(1, len(runs), figsize=(6.5 * len(runs), 3.2), squeeze=False)
        vmax = None
        frames = []
        for run in runs:
            files = read_frames(run)
            best = min(files, key=lambda f: abs(load_frame(f)["time"] - time))
            frames.append(load_frame(best))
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
        fig.savefig(os.path.join(out, f"pressure_field_{time:g}.png"), dpi=100, bbox_inches="tight")
        plt.close(fig)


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
    config = read_config(args.runs[0])
    rho = float(config.get("fluid.density", 1000.0))
    dx = float(config["particle_spacing"])
    h = float(config.get("kernel.h_over_dx", 1.3)) * dx
    labels = args.labels or [json.load(open(os.path.join(r, "summary.json")))["scheme"] for r in args.runs]
    depth = args.depth
    if depth is None:
        first = load_frame(read_frames(args.runs[0])[0])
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
    probes = list(results[labels[0]]["temporal_noise"])
    print(f"{'metric':32s}" + "".join(f"{l:>16s}" for l in labels))
    for name in probes:
        print(f"{'temporal noise ' + name:32s}" + "".join(f"{results[l]['temporal_noise'][name]:16.3e}" for l in labels))
    at_rest = all(results[l]["at_rest"] for l in labels)
    for key in ["spatial_noise"] + (["hydrostatic_l2"] if at_rest else []) + ["wall_seconds", "steps", "mean_dt"]:
        print(f"{key.replace('_', ' '):32s}" + "".join(f"{results[l][key]:16.4g}" for l in labels))
    times = args.times
    if times is None:
        end = load_frame(read_frames(args.runs[0])[-1])["time"]
        times = [round(end * f, 2) for f in (0.25, 0.5, 0.75)]
    plot(args.out, labels, series, args.runs, times)
    print(f"compare.py: wrote {args.out}/metrics.json")


if __name__ == "__main__":
    main()
