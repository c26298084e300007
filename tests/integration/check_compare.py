#!/usr/bin/python3
"""Checks of `isph compare` output (docs/compare.md): the metrics.json schema, the plots, the printed table, and
the claim the command exists to show.

  check_compare.py COMPARE_DIR LOG_FILE
"""
import json
import math
import os
import sys


def fail(msg):
    sys.exit(f"check_compare: {msg}")


def main():
    root, log = sys.argv[1], sys.argv[2]
    path = os.path.join(root, "metrics.json")
    if not os.path.exists(path):
        fail(f"{path} was not written")
    metrics = json.load(open(path))
    for scheme in ("isph", "wcsph"):
        if scheme not in metrics:
            fail(f"metrics.json has no '{scheme}' entry")
        m = metrics[scheme]
        for key in ("wall_seconds", "steps", "mean_dt", "spatial_noise", "temporal_noise", "at_rest"):
            if key not in m:
                fail(f"metrics.json: {scheme}.{key} missing")
        # The dam break's probes p1..p4 (cases/dam_break.yaml) must each have a temporal noise.
        if sorted(m["temporal_noise"]) != ["p1", "p2", "p3", "p4"]:
            fail(f"{scheme}.temporal_noise has probes {sorted(m['temporal_noise'])}, expected p1..p4")
        values = [m["wall_seconds"], m["mean_dt"], m["spatial_noise"], *m["temporal_noise"].values()]
        if not all(math.isfinite(v) and v >= 0.0 for v in values):
            fail(f"{scheme}: a metric is negative or not finite: {m}")
        if m["steps"] < 1:
            fail(f"{scheme}: no steps")
        # The surge reaches the right wall at about 0.45 s, so the lowest probe has a signal to measure: a zero
        # noise would mean the metric saw a dry probe (or a constant), not a smooth pressure.
        if not m["temporal_noise"]["p1"] > 0.0:
            fail(f"{scheme}: temporal noise at p1 is zero: the probe never got wet")
    # The definitions block names the scale the noise metrics are divided by: rho g H, H = 0.3 m for the dam break
    # (to the spacing: the depth is measured from the particles as (max y - min y) + dx).
    scale = metrics["definitions"]["scale_pa"]
    if not abs(scale - 1000.0 * 9.81 * 0.3) < 1e-6 * scale:
        fail(f"definitions.scale_pa = {scale}, expected rho g H = {1000 * 9.81 * 0.3}")
    for png in ["pressure_probes.png"]:
        if not os.path.getsize(os.path.join(root, png)) > 1000:
            fail(f"{png} missing or empty")
    fields = [f for f in os.listdir(root) if f.startswith("pressure_field_") and f.endswith(".png")]
    if len(fields) < 1:
        fail("no pressure_field_<t>.png written")
    table = open(log).read()
    if "spatial noise" not in table or "temporal noise p1" not in table:
        fail("the metric table was not printed")
    # The claim: the projection gives a smoother pressure field than the weakly compressible scheme. Measured at
    # this resolution (dx = 20 mm, to 0.6 s) the ISPH spatial noise is 0.40x WCSPH's (docs/compare.md); requiring
    # only "smaller" leaves a margin of 2.5x for changes in either scheme while still failing if ISPH loses its
    # advantage. ISPH must also take fewer, larger steps (its dt is not bound by a sound speed).
    if not metrics["isph"]["spatial_noise"] < metrics["wcsph"]["spatial_noise"]:
        fail(f"ISPH spatial noise {metrics['isph']['spatial_noise']:.3e} is not below WCSPH's "
             f"{metrics['wcsph']['spatial_noise']:.3e}")
    if not metrics["isph"]["mean_dt"] > 3.0 * metrics["wcsph"]["mean_dt"]:
        fail(f"ISPH mean dt {metrics['isph']['mean_dt']:.3e} is not 3x WCSPH's {metrics['wcsph']['mean_dt']:.3e}")
    print(f"check_compare: spatial noise isph {metrics['isph']['spatial_noise']:.3e} vs wcsph "
          f"{metrics['wcsph']['spatial_noise']:.3e}; mean dt {metrics['isph']['mean_dt']:.3e} vs "
          f"{metrics['wcsph']['mean_dt']:.3e}")


if __name__ == "__main__":
    main()
