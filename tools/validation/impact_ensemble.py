"""The dam-break first impact at p1 as an ensemble: the single-step peak of one run is a random variable (its spread
from run to run is about 40% of its mean, docs/theory.md), so whether it converges with dx and dt is decided
between the means of several runs per setting, with their standard errors.

Members of a setting differ only in the PPE tolerance, pressure_solver.rtol = RTOL0 (1 + RTOL_STEP k), k = 0..n-1
(tools/validation/runs.py, round-off members): every solve is as accurate as the default's, but some stop one Krylov
iteration earlier or later, and the flow, which is chaotic at the impact, takes that difference to a different
impact. Member 0 is the default run.
"""
import json
import math
import os

import numpy as np

from . import isph_io, runs, targets

RTOL0, RTOL_STEP = runs.RTOL0, runs.RTOL_STEP
END = ["--set", "time.end=0.5", "--set", "output.probe_interval=0", "--set", "output.frames=false"]
# The settings of the convergence target (tools/validation/runs.py IMPACT_RUNS, to t = 0.5 s: p1 is wetted by
# 0.44 s in every run so far, and the window is IMPACT_WINDOW = 50 ms), and the members per setting.
SETTINGS = [("dx5", "dx = 5 mm (the case)", [], 12),
            ("dx2.5", "dx = 2.5 mm", ["--set", "particle_spacing=0.0025"], 8),
            ("dt_half", "dx = 5 mm, dt / 2 (both limits halved)",
             ["--set", "time.cfl=0.125", "--set", "time.force_number=0.0625"], 12)]
CASE = "cases/dam_break.yaml"


def members(sizes=None):
    """The runs of the ensemble, longest setting first; `sizes` overrides the members per setting."""
    out = []
    for name, note, args, n in sorted(SETTINGS, key=lambda s: s[0] != "dx2.5"):
        for k in range((sizes or {}).get(name, n)):
            out.append(runs.Run(f"{name}_{k:02d}", CASE, END + args + runs.rtol_args(k), note=note))
    return out


def _stats(values):
    v = np.asarray(values, dtype=float)
    n = len(v)
    std = float(np.std(v, ddof=1)) if n > 1 else float("nan")
    return {"n": n, "mean": float(np.mean(v)), "std": std, "se": std / math.sqrt(n) if n > 1 else float("nan"),
            "median": float(np.median(v)), "min": float(np.min(v)), "max": float(np.max(v)),
            "values": [float(x) for x in v]}


def _ratio(a, b):
    """b.mean / a.mean - 1 and its standard error (first-order propagation of the two standard errors)."""
    r = b["mean"] / a["mean"]
    return {"change": r - 1.0, "se": r * math.hypot(a["se"] / a["mean"], b["se"] / b["mean"])}


def analyse(out):
    """Scores of every member found in `out` and the statistics per setting; written to out/ensemble.json."""
    result = {"settings": {}, "rtol0": RTOL0, "rtol_step": RTOL_STEP, "window_s": targets.IMPACT_WINDOW}
    for name, note, _, _ in SETTINGS:
        scores = []
        for entry in sorted(os.listdir(out)) if os.path.isdir(out) else []:
            path = os.path.join(out, entry)
            if entry.startswith(name + "_") and os.path.isdir(path) and os.path.exists(os.path.join(path, "probes.csv")):
                s = targets.first_impact(path)
                s["run"] = entry
                scores.append(s)
        if not scores:
            continue
        result["settings"][name] = {"note": note, "runs": scores,
                                    "peak": _stats([s["peak"] for s in scores]),
                                    "impulse": _stats([s["impulse"] for s in scores]),
                                    "wet": _stats([s["wet"] for s in scores]),
                                    "mean_dt": float(np.mean([s["mean_dt"] for s in scores]))}
    st = result["settings"]
    if all(k in st for k in ("dx5", "dx2.5", "dt_half")):
        result["dx"] = {q: _ratio(st["dx5"][q], st["dx2.5"][q]) for q in ("peak", "impulse")}
        result["dt"] = {q: _ratio(st["dx5"][q], st["dt_half"][q]) for q in ("peak", "impulse")}
    with open(os.path.join(out, "ensemble.json"), "w") as f:
        json.dump(result, f, indent=1)
    return result


def load(out):
    """The analysis written by `analyse`, or None."""
    r = isph_io.optional_json(out, "ensemble.json")
    return r if r and "dx" in r else None


def table(r):
    """Markdown lines: one row per setting, and the two changes of the means."""
    L = ["| setting | runs | mean dt (s) | peak: mean +- s.e. (kPa) | peak: spread (std / mean) | peak: min, median, "
         "max (kPa) | impulse: mean +- s.e. (Pa s) | wetted at (s, mean) |",
         "|---|---|---|---|---|---|---|---|"]
    for name, v in r["settings"].items():
        p, i = v["peak"], v["impulse"]
        L.append(f"| {v['note']} | {p['n']} | {v['mean_dt']:.2e} | {p['mean'] / 1e3:.1f} +- {p['se'] / 1e3:.1f} | "
                 f"{100 * p['std'] / p['mean']:.0f}% | {p['min'] / 1e3:.1f}, {p['median'] / 1e3:.1f}, "
                 f"{p['max'] / 1e3:.1f} | {i['mean']:.0f} +- {i['se']:.0f} | {v['wet']['mean']:.4f} |")
    L.append("")
    for key, what in (("dx", "dx = 5 -> 2.5 mm"), ("dt", "dt -> dt/2")):
        c = r[key]
        L.append(f"* {what}: mean peak {100 * c['peak']['change']:+.0f}% +- {100 * c['peak']['se']:.0f}%, mean impulse "
                 f"{100 * c['impulse']['change']:+.0f}% +- {100 * c['impulse']['se']:.0f}% (+- one standard error)")
    return L
