#!/usr/bin/env python3
"""Plot particle frames of an isph run (docs/output.md), coloured by a field.

  /usr/bin/python3 tools/plot_frame.py OUT_DIR --times 0.2 0.4 --field pressure --output frames.png

Fluid particles are coloured by the field, wall particles drawn in grey. Needs numpy, h5py and matplotlib
(Debian python3-numpy python3-h5py python3-matplotlib).
"""
import argparse
import sys

import numpy as np

# tools/ is this script's directory, so its packages import directly.
import report_helpers
from validation import isph_io


def draw(ax, frame, field, vmin, vmax):
    """One frame on `ax`: wall particles grey, fluid particles coloured by `field` (its magnitude for a vector)."""
    x = frame["position"]
    value = frame[field]
    if value.ndim > 1:
        value = np.linalg.norm(value, axis=1)
    fluid = frame["kind"] == 0
    ax.scatter(x[~fluid, 0], x[~fluid, 1], s=0.3, c="0.6", linewidths=0)
    image = ax.scatter(x[fluid, 0], x[fluid, 1], s=0.6, c=value[fluid], cmap="viridis", linewidths=0,
                       vmin=vmin, vmax=vmax)
    ax.set_aspect("equal")
    ax.set_title(f"t = {frame['time']:.2f} s")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directory")
    parser.add_argument("--times", type=float, nargs="+", default=[0.0])
    parser.add_argument("--field", default="pressure")
    parser.add_argument("--vmin", type=float)
    parser.add_argument("--vmax", type=float)
    parser.add_argument("--output", default="frames.png")
    parser.add_argument("--columns", type=int, default=2)
    args = parser.parse_args()
    try:
        plt = report_helpers.pyplot()
    except ImportError:
        sys.exit("matplotlib is not installed (Debian package python3-matplotlib): no plot made")
    try:
        isph_io.frame_files(args.directory)
    except RuntimeError as e:  # no frames: a message, not a traceback
        sys.exit(str(e))
    fields = tuple(dict.fromkeys(("position", "kind", args.field)))

    rows = (len(args.times) + args.columns - 1) // args.columns
    cols = min(args.columns, len(args.times))
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, 3.2 * rows), squeeze=False)
    image = None
    for ax, t in zip(axes.ravel(), args.times):
        frame = isph_io.load_frame(isph_io.nearest_frame(args.directory, t), fields)
        image = draw(ax, frame, args.field, args.vmin, args.vmax)
    for ax in axes.ravel()[len(args.times):]:
        ax.axis("off")
    fig.colorbar(image, ax=axes.ravel().tolist(), label=args.field + (" (Pa)" if args.field == "pressure" else ""))
    report_helpers.save(fig, args.output, dpi=110)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
