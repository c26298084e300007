"""The comparison metrics of `isph compare` (docs/compare.md#metrics): how much high-frequency noise a run's pressure
has, in time at the probes and in space over the particles, with the impacts scored separately. The same code
measures every run, whatever its scheme.

Temporal noise at a probe (temporal_noise):
  1. Common rate. Every run's probe samples (time steps of different, varying length) are interpolated linearly onto
     one uniform grid, at the highest sampling rate of the runs compared, so that no run loses content by the
     resampling and every run is filtered by the same digital filter.
  2. Impacts apart. A probe that is dry at the start is wetted by an impact: from its wetting time (the first
     sample with |p| > 1% of rho g H) the impact window of `impact_duration` seconds is scored by its peak, its rise
     time (10% to 90% of the peak) and its impulse (the integral of p), and it is left out of the noise.
  3. Zero-phase low-pass. The signal (the impact window bridged by a straight line, so that the impact's step does
     not ring through the filter) is filtered forwards and backwards by a Butterworth low-pass of order 4 at the
     cut-off `cutoff` (scipy.signal.butter + sosfiltfilt): no phase shift, and |H|^2 = 1 / (1 + (f/fc)^8), so
     content at 2 fc passes with 0.4% of its amplitude.
  4. Noise. The residual p - p_lowpass, taken at the samples the run wrote and each weighted by the time it stands
     for (half the interval to either neighbour), RMS over the noise window: from the end of the latest impact
     window of all runs to the earliest end time, the same window for every run. Divided by rho g H.
Spatial noise (spatial_noise): for every fluid particle farther than 2h from every free-surface and every wall
particle, the residual of its pressure against a kernel-weighted least-squares linear fit of the pressure over its
support (exact for a linear field); RMS over those particles, divided by rho g H, averaged over the frames after the
first.
"""
import numpy as np
from scipy import signal
from scipy.spatial import cKDTree

from validation import isph_io, neighbours

G = 9.81
WET_FRACTION = 0.01  # a probe is wet once |p| exceeds this fraction of rho g H
FILTER_ORDER = 4


# ---------------------------------------------------------------------------------------------------------------
# Time series


def probe_series(directory):
    """(t, {probe: p}) from probes.csv without the sample at the start time: it is taken before any pressure was
    computed (ISPH starts from p = 0, the weakly compressible schemes from their initial density)."""
    probes = isph_io.probes(directory)
    t = probes.pop("time")
    keep = t > t[0] if len(t) > 1 else np.ones(len(t), dtype=bool)
    return t[keep], {name: p[keep] for name, p in probes.items()}


def sampling_rate(t):
    """The run's sampling rate: 1 / the median interval between samples (Hz)."""
    return 1.0 / float(np.median(np.diff(t))) if len(t) > 1 else 0.0


def sample_weights(t):
    """The time each sample stands for: half the interval to either neighbour (the ends get half an interval)."""
    edges = np.concatenate([[t[0]], 0.5 * (t[1:] + t[:-1]), [t[-1]]])
    return np.diff(edges)


def wetting_time(t, p, scale):
    """The first sample time at which |p| exceeds WET_FRACTION of `scale`, or None when the probe is wet from the first
    sample on (no impact) or never wet."""
    wet = np.abs(p) > WET_FRACTION * scale
    if not wet.any() or wet[0]:
        return None
    return float(t[np.argmax(wet)])


def crossing_time(t, p, level):
    """The first time the piecewise-linear signal through (t, p) reaches `level` (p[0] below it)."""
    k = int(np.argmax(p >= level))
    return float(t[k - 1] + (level - p[k - 1]) / (p[k] - p[k - 1]) * (t[k] - t[k - 1]))


def impact_scores(t, p, start, duration):
    """Peak (Pa), rise time (s: from 10% to 90% of the peak on the rising edge, the crossings interpolated linearly
    between samples, from the last dry sample on, so that a rise within one step reads as a fraction of it) and
    impulse (Pa s, trapezoidal integral of p) of the impact window [start, start + duration]."""
    k = (t >= start) & (t <= start + duration)
    tw, pw = t[k], p[k]
    peak_at = int(np.argmax(pw))
    peak = float(pw[peak_at])
    first = int(np.flatnonzero(k)[0])
    edge = slice(max(first - 1, 0), first + peak_at + 1)  # the last dry sample to the peak
    rise = crossing_time(t[edge], p[edge], 0.9 * peak) - crossing_time(t[edge], p[edge], 0.1 * peak)
    return {"start_s": start, "peak_pa": peak, "peak_time_s": float(tw[peak_at]), "rise_time_s": rise,
            "impulse_pa_s": float(np.trapz(pw, tw))}


def bridged(t, p, window):
    """p with the samples inside `window` = (a, b) replaced by the straight line between the samples at its ends."""
    if window is None:
        return p
    a, b = window
    inside = (t > a) & (t < b)
    outside = ~inside
    out = p.copy()
    out[inside] = np.interp(t[inside], t[outside], p[outside])
    return out


def lowpass(t, p, cutoff, rate, window=None):
    """The zero-phase Butterworth low-pass of p(t) at `cutoff` Hz, computed on the uniform grid of `rate` Hz from
    t[0] to t[-1] (p interpolated linearly onto it, the impact `window` bridged) and returned at the times t."""
    grid = np.arange(t[0], t[-1], 1.0 / rate)
    if len(grid) < 4 * FILTER_ORDER:
        return np.full_like(p, np.mean(p))
    sos = signal.butter(FILTER_ORDER, cutoff, btype="low", fs=rate, output="sos")
    smooth = signal.sosfiltfilt(sos, np.interp(grid, t, bridged(t, p, window)))
    return np.interp(t, grid, smooth)


def weighted_rms(t, r, window):
    """RMS of r over the samples with t in window = (a, b), each weighted by the time it stands for."""
    k = (t >= window[0]) & (t <= window[1])
    if k.sum() < 2:
        return float("nan")
    w = sample_weights(t[k])
    return float(np.sqrt(np.sum(w * r[k] ** 2) / np.sum(w)))


def temporal_metrics(series, scale, cutoff, impact_duration):
    """For several runs' probe series [(t, {probe: p}), ...]: per run {"temporal_noise": {probe: noise / scale},
    "impacts": {probe: scores}}, and the definitions used (common rate, noise windows)."""
    rate = max(sampling_rate(t) for t, _ in series)
    names = list(series[0][1])
    end = min(t[-1] for t, _ in series)
    results = [{"temporal_noise": {}, "impacts": {}} for _ in series]
    windows = {}
    for name in names:
        wet = [wetting_time(t, probes[name], scale) for t, probes in series]
        start = max([w + impact_duration for w in wet if w is not None] + [max(t[0] for t, _ in series)])
        windows[name] = [start, end]
        for result, (t, probes), t_wet in zip(results, series, wet):
            p = probes[name]
            impact = None if t_wet is None else (t_wet, t_wet + impact_duration)
            if impact is not None:
                result["impacts"][name] = impact_scores(t, p, t_wet, impact_duration)
            residual = p - lowpass(t, p, cutoff, rate, impact)
            result["temporal_noise"][name] = weighted_rms(t, residual, (start, end)) / scale
    return results, {"common_rate_hz": rate, "noise_windows_s": windows}


# ---------------------------------------------------------------------------------------------------------------
# Space


def interior(x, exclude, radius):
    """Mask of the points of x farther than `radius` from every point of `exclude`."""
    if len(exclude) == 0:
        return np.ones(len(x), dtype=bool)
    distance, _ = cKDTree(exclude).query(x, k=1)
    return distance > radius


def linear_fit_residual(x, p, h, which):
    """For the points x[which]: p_i minus the value at x_i of the least-squares linear fit of p over the points within
    2h, weighted by the Wendland C2 kernel: minimise sum_j W_ij (p_j - a - b . (x_j - x_i))^2; the residual p_i - a
    is zero for any linear p."""
    i, j, r = neighbours.pairs(x, 2.0 * h)
    keep = which[i]
    i, j, r = i[keep], j[keep], r[keep]
    w = neighbours.wendland_c2(r, h, x.shape[1])
    basis = np.hstack([np.ones((len(i), 1)), x[j] - x[i]])  # [1, x_j - x_i]
    n = len(x)
    dim = basis.shape[1]
    moment = np.zeros((n, dim, dim))
    rhs = np.zeros((n, dim))
    np.add.at(moment, i, w[:, None, None] * basis[:, :, None] * basis[:, None, :])
    np.add.at(rhs, i, (w * p[j])[:, None] * basis)
    rows = np.flatnonzero(which)
    coefficients = np.linalg.solve(moment[rows], rhs[rows][:, :, None])[:, 0, 0]
    return p[rows] - coefficients


def frame_spatial_noise(frame, h, scale):
    """RMS of the linear-fit residual over the fluid particles farther than 2h from the free surface and the walls,
    divided by `scale`; NaN when there is no such particle."""
    fluid = frame["kind"] == 0
    x, p = frame["position"][fluid], frame["pressure"][fluid]
    surface = frame["position"][fluid & (frame["free_surface"] != 0)]
    walls = frame["position"][~fluid]
    core = interior(x, surface, 2.0 * h) & interior(x, walls, 2.0 * h)
    if not core.any():
        return float("nan")
    return float(np.sqrt(np.mean(linear_fit_residual(x, p, h, core) ** 2)) / scale)


def spatial_noise(files, h, scale):
    """frame_spatial_noise averaged over the frames after the first (the initial state, before any pressure was
    computed); frames with no interior particle are left out."""
    values = [frame_spatial_noise(isph_io.load_frame(path), h, scale) for path in files[1:]]
    values = [v for v in values if np.isfinite(v)]
    return float(np.mean(values)) if values else float("nan")
