#!/usr/bin/python3
"""Checks of `isph compare` output (docs/compare.md): the metrics.json schema for the three schemes, the plots, the
printed table, the temporal metric on signals of known noise, and the claims the comparison exists to show.

  check_compare.py COMPARE_DIR LOG_FILE
"""
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

import compare  # noqa: E402
import compare_metrics  # noqa: E402
from validation import isph_io  # noqa: E402

SCHEMES = ("isph", "wcsph", "riemann")
RHO_G_H = 1000.0 * 9.81 * 0.3  # the dam break's scale: H = 0.3 m


def fail(msg):
    sys.exit(f"check_compare: {msg}")


def check_schema(metrics):
    for scheme in SCHEMES:
        if scheme not in metrics:
            fail(f"metrics.json has no '{scheme}' entry")
        m = metrics[scheme]
        for key in ("wall_seconds", "steps", "mean_dt", "spatial_noise", "temporal_noise", "impacts", "at_rest"):
            if key not in m:
                fail(f"metrics.json: {scheme}.{key} missing")
        # The dam break's probes p1..p4 (cases/dam_break.yaml) must each have a temporal noise and, being dry at the
        # start, at least the impact that wets them.
        for key in ("temporal_noise", "impacts"):
            if sorted(m[key]) != ["p1", "p2", "p3", "p4"]:
                fail(f"{scheme}.{key} has probes {sorted(m[key])}, expected p1..p4")
        if not all(len(impacts) >= 1 for impacts in m["impacts"].values()):
            fail(f"{scheme}: a probe has no wetting impact: {m['impacts']}")
        values = [m["wall_seconds"], m["mean_dt"], m["spatial_noise"], *m["temporal_noise"].values()]
        if not all(math.isfinite(v) and v >= 0.0 for v in values):
            fail(f"{scheme}: a metric is negative or not finite: {m}")
        if m["steps"] < 1:
            fail(f"{scheme}: no steps")
        # The fluid's energy (log.csv): the tank's walls are at rest, so by the end, past the surge's impact on the
        # right wall (about 0.45 s), every scheme has lost energy, whatever it dissipates with.
        e = m.get("energy")
        if not e or not all(math.isfinite(e[k]) for k in ("start_j", "end_j", "max_excess_j", "released_j")):
            fail(f"metrics.json: {scheme}.energy missing or not finite: {e}")
        if not e["end_j"] < e["start_j"]:
            fail(f"{scheme}: the fluid's energy rose from {e['start_j']} to {e['end_j']} J in a closed tank")
        # The surge reaches the right wall at about 0.45 s, so every probe has a signal to measure: a zero noise would
        # mean the metric saw a dry probe (or a constant), not a smooth pressure.
        if not min(m["temporal_noise"].values()) > 0.0:
            fail(f"{scheme}: a temporal noise is zero: a probe never got wet")
    d = metrics["definitions"]
    # The scale the noise metrics are divided by: rho g H, H = 0.3 m for the dam break (the depth is measured from
    # the particles as (max y - min y) + dx).
    if not abs(d["scale_pa"] - RHO_G_H) < 1e-6 * RHO_G_H:
        fail(f"definitions.scale_pa = {d['scale_pa']}, expected rho g H = {RHO_G_H}")
    # The default cut-off 2 sqrt(g/H) and a noise window after every impact window, inside the run.
    if not abs(d["cutoff_hz"] - 2.0 * math.sqrt(9.81 / 0.3)) < 1e-9:
        fail(f"definitions.cutoff_hz = {d['cutoff_hz']}, expected 2 sqrt(g/H)")
    for probe, window in d["noise_windows_s"].items():
        if not window["duration_s"] > 0.0:
            fail(f"the noise window of {probe} is empty: {window}")


def check_outputs(root, log):
    if not os.path.getsize(os.path.join(root, "pressure_probes.png")) > 1000:
        fail("pressure_probes.png missing or empty")
    fields = [f for f in os.listdir(root) if f.startswith("pressure_field_") and f.endswith(".png")]
    if len(fields) < 1:
        fail("no pressure_field_<t>.png written")
    table = open(log).read()
    for row in ("spatial noise", "temporal noise p1", "first impact p1 peak"):
        if row not in table:
            fail(f"the metric table was not printed (no row '{row}')")


def synthetic_run(dt, noise, duration=1.5, wet=0.3):
    """Probe samples (t, {"p": p}) of a known signal: dry until `wet`, then a smooth rise of 0.5 rho g H over about
    0.1 s with a slow (1.5 Hz) swing, an impact (a 10 rho g H triangle over the first 8 ms), plus noise(t, k)."""
    t = np.cumsum(dt)
    s = np.clip(t - wet, 0.0, None)
    physical = RHO_G_H * (0.5 * (1.0 - np.exp(-(s / 0.1) ** 2)) + 0.1 * np.sin(2.0 * np.pi * 1.5 * s) * (s > 0))
    impact = 10.0 * RHO_G_H * np.clip(1.0 - np.abs(s - 0.004) / 0.004, 0.0, None)
    p = np.where(t > wet, physical + impact + noise(t, np.arange(len(t))), 0.0)
    keep = t <= duration
    return t[keep], {"p": p[keep]}


def check_temporal_metric_on_known_noise():
    """The temporal metric on two synthetic runs sampled like ISPH (dt about 2.5 ms, varying by 30%) and like WCSPH
    (dt 0.24 ms): a step-to-step jitter of RMS 0.05 rho g H on the first, a 20 Hz ringing (the quarter-wave frequency
    c0 / (4 H) of WCSPH's column) of RMS 0.1 rho g H on the second, the same smooth signal and impact on both. The
    metric must return the noise RMS: the impact window is left out, the smooth signal passes the low-pass (its content
    lies below 2 Hz), the jitter is removed by it entirely and measured at the samples, and of the ringing the
    Butterworth of order 4 at fc = 11.4 Hz keeps |H(20 Hz)| = 1/(1 + (20/11.4)^8) = 1.1% as 'mean'. The tolerance, 3%,
    is that leakage plus the RMS of a sinusoid over a window that is not a whole number of periods (up to 1/(2 pi f T),
    0.8% for T = 1 s). The previous metric (a 0.02 s moving average) would have counted 24% of the ringing and failed."""
    rng = np.random.default_rng(1)
    dt_isph = 2.5e-3 * (1.0 + 0.3 * np.sin(np.linspace(0.0, 9.0, 700))) * (1.0 + 0.05 * rng.standard_normal(700))
    jitter = synthetic_run(dt_isph, lambda t, k: 0.05 * RHO_G_H * (-1.0) ** k)
    dt_wcsph = np.full(int(1.6 / 2.4e-4), 2.4e-4)
    ringing = synthetic_run(dt_wcsph, lambda t, k: 0.1 * RHO_G_H * math.sqrt(2.0) * np.sin(2.0 * np.pi * 20.0 * t))
    cutoff = compare.CUTOFF_PER_GRAVITY_RATE * math.sqrt(9.81 / 0.3)
    results, _ = compare_metrics.temporal_metrics([jitter, ringing], RHO_G_H, cutoff, compare.IMPACT_DURATION)
    for result, expected, what, run in ((results[0], 0.05, "jitter", jitter), (results[1], 0.1, "20 Hz ringing", ringing)):
        measured = result["temporal_noise"]["p"]
        if not abs(measured - expected) < 0.03 * expected:
            fail(f"temporal metric on a known {what} of RMS {expected} rho g H returned {measured:.4f}")
        if len(result["impacts"]["p"]) != 1:
            fail(f"{len(result['impacts']['p'])} impacts found in the synthetic {what} run, which has one")
        peak = result["impacts"]["p"][0]["peak_pa"] / RHO_G_H
        # The impact's peak, 10 rho g H, as sampled: the nearest sample lies within dt/2 of the apex of the 4 ms
        # flanks, so up to 10 dt/(2 x 4 ms) below it; plus the smooth signal and the noise (within 0.3 rho g H).
        slack = 10.0 * np.diff(run[0]).max() / 8e-3 + 0.3
        if not abs(peak - 10.0) < slack:
            fail(f"impact peak of the synthetic {what} run is {peak:.2f} rho g H, expected 10")
    print(f"check_compare: known noise recovered: jitter {results[0]['temporal_noise']['p']:.4f} (0.05), "
          f"ringing {results[1]['temporal_noise']['p']:.4f} (0.1)")


def fronts(directory):
    """(times, foremost fluid x) of the frames."""
    times, x = [], []
    for path in isph_io.frame_files(directory):
        fr = isph_io.load_frame(path)
        times.append(fr["time"])
        x.append(fr["position"][fr["kind"] == 0, 0].max())
    return np.array(times), np.array(x)


def check_fronts(root):
    """The Riemann-SPH surge front against the ISPH and WCSPH fronts at the same resolution (the issue's physics test),
    until the front comes within 0.2 m of the far wall (x = 1.61 m)."""
    t, riemann = fronts(os.path.join(root, "riemann"))
    x0 = riemann[0]
    for reference in ("isph", "wcsph"):
        t_ref, x_ref = fronts(os.path.join(root, reference))
        if not np.allclose(t, t_ref):
            fail(f"the riemann and {reference} runs wrote frames at different times")
        before = (x_ref < 1.41) & (t > 0.1)
        # Relative to the distance travelled. The schemes differ in the dissipation they put at the bed (WCSPH's
        # artificial viscosity acts between fluid and wall particles, the Riemann wall reflects the normal velocity only
        # and adds none, ISPH has its collision step): measured at dx = 20 mm the Riemann front runs 4-7% ahead of
        # ISPH's and 5-11% ahead of WCSPH's. 15% allows that spread, not a front held back by the wall or running
        # away from the others.
        deviation = np.abs(riemann[before] - x_ref[before]) / (x_ref[before] - x0)
        if not deviation.max() < 0.15:
            fail(f"riemann front differs from {reference}'s by {deviation.max():.3f} of the distance travelled")
        print(f"check_compare: riemann front within {deviation.max():.3f} of {reference}'s (distance travelled)")
    # No front outruns the inviscid shallow-water (Ritter) front x0 + 2 sqrt(g H) t.
    ritter = x0 + 2.0 * math.sqrt(9.81 * 0.3) * t
    if not np.all(riemann <= ritter + 0.02):
        fail("the riemann front outruns the inviscid Ritter front 2 sqrt(g H) t")


def check_claims(metrics):
    isph, wcsph, riemann = (metrics[s] for s in SCHEMES)
    # Spatial: the projection gives a smoother pressure field than the weakly compressible schemes. Measured at this
    # resolution (dx = 20 mm, to 0.6 s): ISPH's spatial noise is 0.23x WCSPH's and 0.5x Riemann-SPH's; requiring only
    # "smaller" leaves a margin of 2x for changes in either scheme while still failing if ISPH loses its advantage.
    for other, name in ((wcsph, "WCSPH"), (riemann, "Riemann-SPH")):
        if not isph["spatial_noise"] < other["spatial_noise"]:
            fail(f"ISPH spatial noise {isph['spatial_noise']:.3e} is not below {name}'s {other['spatial_noise']:.3e}")
    # Temporal: the Riemann solver's dissipation damps the acoustic ringing that WCSPH's artificial viscosity
    # (alpha = 0.02) leaves: measured at dx = 20 mm (to 0.6 s) the Riemann temporal noise is 0.33-0.62x WCSPH's at the
    # four probes, and 0.32-0.92x at dx = 5 mm to 1.5 s (docs/compare.md); "smaller at every probe" leaves a margin of
    # 1.6x here.
    for probe, noise in wcsph["temporal_noise"].items():
        if not riemann["temporal_noise"][probe] < noise:
            fail(f"Riemann-SPH temporal noise at {probe} {riemann['temporal_noise'][probe]:.3e} is not below "
                 f"WCSPH's {noise:.3e}")
    # Cost: ISPH takes fewer, larger steps (its dt is not bound by a sound speed); the two weakly compressible schemes
    # share the acoustic time step.
    if not isph["mean_dt"] > 3.0 * wcsph["mean_dt"]:
        fail(f"ISPH mean dt {isph['mean_dt']:.3e} is not 3x WCSPH's {wcsph['mean_dt']:.3e}")
    if not abs(riemann["mean_dt"] / wcsph["mean_dt"] - 1.0) < 0.1:
        fail(f"Riemann-SPH mean dt {riemann['mean_dt']:.3e} is not WCSPH's {wcsph['mean_dt']:.3e} (same acoustic CFL)")
    print("check_compare: " + "; ".join(
        f"{s}: spatial {metrics[s]['spatial_noise']:.3e}, temporal p1 {metrics[s]['temporal_noise']['p1']:.3e}, "
        f"mean dt {metrics[s]['mean_dt']:.3e}" for s in SCHEMES))


def main():
    root, log = sys.argv[1], sys.argv[2]
    path = os.path.join(root, "metrics.json")
    if not os.path.exists(path):
        fail(f"{path} was not written")
    metrics = json.load(open(path))
    check_schema(metrics)
    check_outputs(root, log)
    check_temporal_metric_on_known_noise()
    check_fronts(root)
    check_claims(metrics)


if __name__ == "__main__":
    main()
