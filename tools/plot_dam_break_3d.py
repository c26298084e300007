#!/usr/bin/env python3
"""Plot the probe and gauge signals of a run of cases/dam_break_3d.yaml (SPHERIC benchmark Test 2) and print their
peaks.

  /usr/bin/python3 tools/plot_dam_break_3d.py OUT_DIR [--output-dir DIR]
  /usr/bin/python3 tools/plot_dam_break_3d.py OUT_DIR OTHER_DIR ... --labels A B ... --output-dir DIR

Reads OUT_DIR/probes.csv and OUT_DIR/gauges.csv (docs/output.md) and writes into DIR (default OUT_DIR):

  probes_front.png   P1..P4, the obstacle's front face (Pa, against t)
  probes_top.png     P5..P8, the obstacle's top face
  gauges.png         H1..H4, the water depth (m) at the gauges

and prints the peak of P1..P8 (value and time) and the maximum of H1..H4 (value and time). With several run
directories (e.g. two resolutions) it prints the peaks of each and writes resolutions.png instead: P1..P4 and
H1..H4 of every run overlaid, one panel per signal, over the time the runs share. A dry probe reads 0
and a dry gauge the bottom of the domain (docs/output.md); the gauges are plotted and reported as depth above
the floor z = 0, with a dry gauge at 0. No experimental data are overlaid: none are in the repository. Needs numpy
and matplotlib (Debian python3-numpy python3-matplotlib).
"""
import argparse
import os
import sys

import numpy as np

# tools/ is this script's directory, so its packages import directly.
import report_helpers
from validation import isph_io

FRONT = ("p1", "p2", "p3", "p4")
TOP = ("p5", "p6", "p7", "p8")
GAUGES = ("h1", "h2", "h3", "h4")
FLOOR = 0.0  # the tank floor of cases/dam_break_3d.yaml (m)


def columns(table, names, path):
    missing = [n for n in names if n not in table]
    if missing:
        sys.exit(f"{path} has no column(s) {', '.join(missing)}: not a run of cases/dam_break_3d.yaml?")
    return [table[n] for n in names]


def peak(t, values):
    k = int(np.argmax(values))
    return float(values[k]), float(t[k])


def plot(plt, t, signals, names, ylabel, title, path):
    fig, ax = plt.subplots(figsize=(8.0, 3.6))
    for name, v in zip(names, signals):
        ax.plot(t, v, lw=0.8, label=name.upper())
    ax.set_xlabel("t (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(ncol=len(names), fontsize="small")
    report_helpers.save(fig, path, dpi=110)
    print(f"wrote {path}")


def load(directory):
    """The probe and gauge signals of one run: (probes table, front, top, gauge depths)."""
    probes_path = os.path.join(directory, "probes.csv")
    gauges_path = os.path.join(directory, "gauges.csv")
    for path in (probes_path, gauges_path):
        if not os.path.exists(path):
            sys.exit(f"{path} not found")
    probes = isph_io.probes(directory)
    gauges = isph_io.gauges(directory)
    front = columns(probes, FRONT, probes_path)
    top = columns(probes, TOP, probes_path)
    # A dry gauge reads the bottom of the domain, below the floor: clip to the floor so that it plots as depth 0.
    depth = [np.maximum(h - FLOOR, 0.0) for h in columns(gauges, GAUGES, gauges_path)]
    return probes, gauges, front, top, depth


def report(label, probes, gauges, front, top, depth):
    print(f"{label}probe peaks (Pa):")
    for name, v in zip(FRONT + TOP, front + top):
        value, time = peak(probes["time"], v)
        print(f"  {name.upper()}: {value:10.1f} Pa at t = {time:.4f} s")
    print(f"{label}gauge maxima (water depth, m):")
    for name, v in zip(GAUGES, depth):
        value, time = peak(gauges["time"], v)
        print(f"  {name.upper()}: {value:.4f} m at t = {time:.4f} s")


def plot_runs(plt, runs, labels, path):
    """P1..P4 and H1..H4 of several runs overlaid, up to the end time they share."""
    t_end = min(min(r[0]["time"][-1], r[1]["time"][-1]) for r in runs)
    fig, axes = plt.subplots(4, 2, figsize=(10.0, 9.0), sharex=True)
    for row in range(4):
        for label, (probes, gauges, front, _, depth) in zip(labels, runs):
            tp, tg = probes["time"], gauges["time"]
            axes[row][0].plot(tp[tp <= t_end], front[row][tp <= t_end], lw=0.7, label=label)
            axes[row][1].plot(tg[tg <= t_end], depth[row][tg <= t_end], lw=0.8, label=label)
        axes[row][0].set_ylabel(f"{FRONT[row].upper()} (Pa)")
        axes[row][1].set_ylabel(f"{GAUGES[row].upper()} depth (m)")
        for ax in axes[row]:
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize="small")
    axes[-1][0].set_xlabel("t (s)")
    axes[-1][1].set_xlabel("t (s)")
    report_helpers.save(fig, path, dpi=110)
    print(f"wrote {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory", nargs="+")
    parser.add_argument("--labels", nargs="+", help="one label per run directory (default: the directories)")
    parser.add_argument("--output-dir", help="where the PNGs go (default: the first run directory)")
    args = parser.parse_args()
    labels = args.labels or args.directory
    if len(labels) != len(args.directory):
        sys.exit(f"{len(labels)} labels for {len(args.directory)} run directories")
    out = args.output_dir or args.directory[0]
    runs = [load(d) for d in args.directory]
    for label, run in zip(labels, runs):
        report(f"{label}: " if len(runs) > 1 else "", *run)

    try:
        plt = report_helpers.pyplot()
    except ImportError:
        sys.exit("matplotlib is not installed (Debian package python3-matplotlib): no plot made")
    os.makedirs(out, exist_ok=True)
    if len(runs) > 1:
        plot_runs(plt, runs, labels, os.path.join(out, "resolutions.png"))
        return
    probes, gauges, front, top, depth = runs[0]
    plot(plt, probes["time"], front, FRONT, "p (Pa)", "Obstacle front face x = 0.8245 m",
         os.path.join(out, "probes_front.png"))
    plot(plt, probes["time"], top, TOP, "p (Pa)", "Obstacle top face z = 0.161 m", os.path.join(out, "probes_top.png"))
    plot(plt, gauges["time"], depth, GAUGES, "water depth (m)", "Gauges", os.path.join(out, "gauges.png"))


if __name__ == "__main__":
    main()
