#!/usr/bin/python3
"""The study behind the comparison metrics of tools/compare_metrics.py (docs/compare.md#metrics): what the previous
metric did, checked on known signals and fields, and how the temporal noise depends on the choices of the new one.

  /usr/bin/python3 tools/compare_study.py COMPARE_DIR [--labels isph wcsph riemann] [--reference wcsph]
                                          [--hydrostatic RUN] --out DIR

COMPARE_DIR is the output of `isph compare` (COMPARE_DIR/<label>/ are the runs). Writes DIR/metric_study.json and,
with matplotlib, DIR/metric_sensitivity.png, and prints the tables docs/compare.md quotes:

  1. the previous metric's centred moving average (0.02 s) against sinusoids: the fraction of a ringing of frequency f
     it passed into its "mean" (the review's 76% at 20 Hz), at the frequency where the reference run's residual
     spectrum peaks;
  2. the spatial noise of the exact hydrostatic field rho g (H - y) on the particles of a still tank (--hydrostatic):
     the previous Shepard-average metric against the linear-fit metric (the review's 1.1e-3);
  3. the temporal noise of every run and its ratio to the reference run for cut-offs from 1/4 to 8 times the default
     2 sqrt(g/H), for impact windows of 10, 20 and 50 ms, and for impact levels of 2, 3 and 5 rho g H (and none: only
     the wetting impacts).
"""
import argparse
import json
import os

import numpy as np
from scipy import signal

import compare
import compare_metrics
import report_helpers
from validation import isph_io, neighbours

G = compare_metrics.G
OLD_WINDOW = 0.02  # s, the previous metric's moving-average window


def old_moving_average(t, p, window):
    """The previous metric: the centred moving average of p over `window` seconds (the mean of the samples with
    |t - t_k| <= window/2)."""
    csum = np.concatenate([[0.0], np.cumsum(p)])
    lo = np.searchsorted(t, t - 0.5 * window, side="left")
    hi = np.searchsorted(t, t + 0.5 * window, side="right")
    return (csum[hi] - csum[lo]) / (hi - lo)


def old_pass_through(frequency, dt=6e-5, duration=1.5):
    """Amplitude fraction of a sinusoid of `frequency` that the moving average keeps (counted as 'mean'), on samples
    dt apart; the continuous answer is sinc(f w)."""
    t = np.arange(0.0, duration, dt)
    p = np.sin(2.0 * np.pi * frequency * t)
    inner = (t > OLD_WINDOW) & (t < duration - OLD_WINDOW)
    kept = old_moving_average(t, p, OLD_WINDOW)[inner]
    return float(np.sqrt(np.mean(kept ** 2) / np.mean(p[inner] ** 2)))


def old_temporal_noise(run, scale):
    """The previous metric on a run: per probe, the RMS over the samples of p minus its 0.02 s moving average, / scale."""
    t, probes = compare_metrics.probe_series(run)
    return {name: float(np.sqrt(np.mean((p - old_moving_average(t, p, OLD_WINDOW)) ** 2)) / scale)
            for name, p in probes.items()}


def new_pass_through(frequency, cutoff, rate=8000.0, duration=1.5):
    """The same for the zero-phase Butterworth low-pass of the new metric: |H(f)|^2 = 1/(1 + (f/fc)^8)."""
    t = np.arange(0.0, duration, 1.0 / rate)
    p = np.sin(2.0 * np.pi * frequency * t)
    inner = (t > 0.3) & (t < duration - 0.3)
    kept = compare_metrics.lowpass(t, p, cutoff, rate)[inner]
    return float(np.sqrt(np.mean(kept ** 2) / np.mean(p[inner] ** 2)))


def residual_peak_frequency(run, probe, cutoff, window):
    """The frequency (Hz) at which the power spectrum of the run's high-pass residual at `probe` peaks, over the noise
    window (Welch, 0.2 s segments on a uniform grid at the run's own rate)."""
    t, probes = compare_metrics.probe_series(run)
    rate = compare_metrics.sampling_rate(t)
    grid = np.arange(window[0], window[1], 1.0 / rate)
    residual = probes[probe] - compare_metrics.lowpass(t, probes[probe], cutoff, rate)
    f, power = signal.welch(np.interp(grid, t, residual), fs=rate, nperseg=int(0.2 * rate))
    return float(f[np.argmax(power)])


def hydrostatic_field_noise(run):
    """Old and new spatial noise of the exact field rho g (H - y) on the last frame's particles of a still tank."""
    rho, dx, h = compare.case_constants(run)
    depth = compare.fluid_depth(run, dx)
    frame = isph_io.load_frame(isph_io.frame_files(run)[-1])
    fluid = frame["kind"] == 0
    x = frame["position"][fluid]
    exact = rho * G * (depth - x[:, -1])
    scale = rho * G * depth
    old = float(np.sqrt(np.mean((exact - neighbours.shepard_average(x, exact, h)) ** 2)) / scale)
    frame["pressure"] = frame["pressure"].copy()
    frame["pressure"][fluid] = exact
    return {"run": run, "dx": dx, "old_shepard": old, "new_linear_fit": compare_metrics.frame_spatial_noise(
        frame, h, scale)}


def sensitivity(runs, labels, scale, default_fc, cutoffs, durations, levels):
    """Temporal noise of every run per probe: for each cut-off, each impact window and each impact level, the other two
    choices at their defaults."""
    series = [compare_metrics.probe_series(run) for run in runs]

    def noise(fc, duration, level):
        results, _ = compare_metrics.temporal_metrics(series, scale, fc, duration, level)
        return {label: r["temporal_noise"] for label, r in zip(labels, results)}

    return ({f"{fc:.4g}": noise(fc, compare.IMPACT_DURATION, compare_metrics.IMPACT_LEVEL) for fc in cutoffs},
            {f"{d:g}": noise(default_fc, d, compare_metrics.IMPACT_LEVEL) for d in durations},
            {f"{a:g}": noise(default_fc, compare.IMPACT_DURATION, a) for a in levels})


def print_sensitivity(title, table, labels, reference):
    print(f"\n{title}")
    probes = list(next(iter(table.values()))[labels[0]])
    print(f"{'':10s}" + "".join(f"{label + ' ' + p:>16s}" for label in labels for p in probes))
    for key, row in table.items():
        values = "".join(f"{row[label][p]:16.3e}" for label in labels for p in probes)
        print(f"{key:10s}" + values)
    for label in labels:
        if label == reference:
            continue
        for key, row in table.items():
            ratios = " ".join(f"{p} {row[label][p] / row[reference][p]:.2f}" for p in probes)
            print(f"  {label}/{reference} at {key}: {ratios}")


def plot_sensitivity(out, by_cutoff, labels, reference, default_fc):
    try:
        plt = report_helpers.pyplot()
    except ImportError:
        print("compare_study.py: matplotlib is not installed: plot skipped")
        return
    cutoffs = np.array([float(k) for k in by_cutoff])
    probes = list(next(iter(by_cutoff.values()))[labels[0]])
    others = [l for l in labels if l != reference]
    fig, axes = plt.subplots(1, len(others), figsize=(6 * len(others), 3.6), squeeze=False)
    for ax, label in zip(axes[0], others):
        for p in probes:
            ratio = [by_cutoff[k][label][p] / by_cutoff[k][reference][p] for k in by_cutoff]
            ax.semilogx(cutoffs, ratio, marker="o", label=p)
        ax.axvline(default_fc, color="0.5", ls="--", lw=0.8)
        ax.axhline(1.0, color="0.3", lw=0.5)
        ax.set_xlabel("cut-off (Hz)")
        ax.set_ylabel(f"temporal noise {label} / {reference}")
        ax.legend(fontsize=8)
    fig.tight_layout()
    report_helpers.save(fig, os.path.join(out, "metric_sensitivity.png"), dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("compare_dir")
    parser.add_argument("--labels", nargs="+", default=["isph", "wcsph", "riemann"])
    parser.add_argument("--reference", default="wcsph")
    parser.add_argument("--hydrostatic", default=None, help="a still-tank run for the spatial-metric check")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    runs = [os.path.join(args.compare_dir, label) for label in args.labels]
    rho, dx, _ = compare.case_constants(runs[0])
    depth = compare.fluid_depth(runs[0], dx)
    scale = rho * G * depth
    default_fc = compare.CUTOFF_PER_GRAVITY_RATE * np.sqrt(G / depth)
    cutoffs = [default_fc * f for f in (0.25, 0.5, 1.0, 2.0, 4.0, 8.0)]
    study = {"scale_pa": scale, "depth_m": depth, "default_cutoff_hz": default_fc}
    _, windows = compare_metrics.temporal_metrics([compare_metrics.probe_series(r) for r in runs], scale, default_fc,
                                                  compare.IMPACT_DURATION)
    reference_run = runs[args.labels.index(args.reference)]
    peaks = {p: residual_peak_frequency(reference_run, p, default_fc, (w["from_s"], w["to_s"])) for p, w in
             windows["noise_windows_s"].items()}
    frequencies = sorted(set([5.0, 10.0, 20.0, 40.0, 80.0] + [round(f, 1) for f in peaks.values()]))
    study["pass_through"] = {f"{f:g}": {"old_moving_average": old_pass_through(f),
                                        "new_lowpass": new_pass_through(f, default_fc)} for f in frequencies}
    study["reference_residual_peak_hz"] = peaks
    print(f"{args.reference} residual spectrum peaks (Hz): " + ", ".join(f"{p} {f:.1f}" for p, f in peaks.items()))
    print("fraction of a sinusoid's amplitude kept as 'mean' (the rest counts as noise):")
    for f, v in study["pass_through"].items():
        print(f"  {f:>6s} Hz: moving average 0.02 s {v['old_moving_average']:.3f}, "
              f"Butterworth at {default_fc:.1f} Hz {v['new_lowpass']:.4f}")
    study["old_temporal_noise"] = {label: old_temporal_noise(run, scale) for label, run in zip(args.labels, runs)}
    print("previous metric (0.02 s moving average, RMS over samples):")
    for label, noise in study["old_temporal_noise"].items():
        print(f"  {label}: " + " ".join(f"{p} {v:.3f}" for p, v in noise.items()))
    if args.hydrostatic:
        study["hydrostatic_exact_field"] = hydrostatic_field_noise(args.hydrostatic)
        print("spatial noise of the exact hydrostatic field:", study["hydrostatic_exact_field"])
    by_cutoff, by_duration, by_level = sensitivity(runs, args.labels, scale, default_fc, cutoffs,
                                                   [0.01, compare.IMPACT_DURATION, 0.05], [2.0, 3.0, 5.0, 1e9])
    study["temporal_noise_by_cutoff_hz"] = by_cutoff
    study["temporal_noise_by_impact_duration_s"] = by_duration
    study["temporal_noise_by_impact_level"] = by_level
    print_sensitivity("temporal noise by cut-off (Hz):", by_cutoff, args.labels, args.reference)
    print_sensitivity("temporal noise by impact window (s):", by_duration, args.labels, args.reference)
    print_sensitivity("temporal noise by impact level (rho g H; 1e9: wetting impacts only):", by_level, args.labels,
                      args.reference)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "metric_study.json"), "w") as f:
        json.dump(study, f, indent=2)
    plot_sensitivity(args.out, by_cutoff, args.labels, args.reference, default_fc)
    print(f"compare_study.py: wrote {args.out}/metric_study.json")


if __name__ == "__main__":
    main()
