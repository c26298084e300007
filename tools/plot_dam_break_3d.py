#!/usr/bin/env python3
"""Plot the probe and gauge signals of a run of cases/dam_break_3d.yaml (SPHERIC benchmark Test 2) and print their
peaks.

  /usr/bin/python3 tools/plot_dam_break_3d.py OUT_DIR [--output-dir DIR]

Reads OUT_DIR/probes.csv and OUT_DIR/gauges.csv (docs/output.md) and writes into DIR (default OUT_DIR):

  probes_front.png   P1..P4, the obstacle's front face (Pa, against t)
  probes_top.png     P5..P8, the obstacle's top face
  gauges.png         H1..H4, the water depth (m) at the gauges

and prints the peak of P1..P8 (value and time) and the maximum of H1..H4 (value and time). A dry probe reads 0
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


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--output-dir", help="where the PNGs go (default: the run directory)")
    args = parser.parse_args()
    out = args.output_dir or args.directory
    probes_path = os.path.join(args.directory, "probes.csv")
    gauges_path = os.path.join(args.directory, "gauges.csv")
    for path in (probes_path, gauges_path):
        if not os.path.exists(path):
            sys.exit(f"{path} not found")
    probes = isph_io.probes(args.directory)
    gauges = isph_io.gauges(args.directory)
    front = columns(probes, FRONT, probes_path)
    top = columns(probes, TOP, probes_path)
    # A dry gauge reads the bottom of the domain, below the floor: clip to the floor so that it plots as depth 0.
    depth = [np.maximum(h - FLOOR, 0.0) for h in columns(gauges, GAUGES, gauges_path)]

    print("probe peaks (Pa):")
    for name, v in zip(FRONT + TOP, front + top):
        value, time = peak(probes["time"], v)
        print(f"  {name.upper()}: {value:10.1f} Pa at t = {time:.4f} s")
    print("gauge maxima (water depth, m):")
    for name, v in zip(GAUGES, depth):
        value, time = peak(gauges["time"], v)
        print(f"  {name.upper()}: {value:.4f} m at t = {time:.4f} s")

    try:
        plt = report_helpers.pyplot()
    except ImportError:
        sys.exit("matplotlib is not installed (Debian package python3-matplotlib): no plot made")
    os.makedirs(out, exist_ok=True)
    plot(plt, probes["time"], front, FRONT, "p (Pa)", "Obstacle front face x = 0.8245 m",
         os.path.join(out, "probes_front.png"))
    plot(plt, probes["time"], top, TOP, "p (Pa)", "Obstacle top face z = 0.161 m", os.path.join(out, "probes_top.png"))
    plot(plt, gauges["time"], depth, GAUGES, "water depth (m)", "Gauges", os.path.join(out, "gauges.png"))


if __name__ == "__main__":
    main()
