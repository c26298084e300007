"""The comparison metrics of `isph compare` (docs/compare.md#metrics): how much high-frequency noise a run's pressure
has, in time at the probes and in space over the particles, with the impacts scored separately. The same code
measures every run, whatever its scheme.

Temporal noise at a probe (temporal_noise):
  1. Common rate. Every run's probe samples (time steps of different, varying length) are interpolated linearly onto
     one uniform grid, at the highest sampling rate of the runs compared, so that no run loses content by the
     resampling and every run is filtered by the same digital filter.
  2. Impacts apart. A probe that is dry at the start is wetted by an impact: the window of `impact_duration`
     seconds from its wetting time (the first sample with |p| > 1% of rho g H). A later pressure above 3 rho g H is an
     impact too when the probe was below that for one period of the cut-off before it, with a window from half
     `impact_duration` before to `impact_duration` after it. Each window is
     scored by its peak, its rise time (10% to 90% of the rise) and its impulse (the integral of p above the pressure
     just before the window), and left out of the noise.
  3. Zero-phase low-pass. The signal (the impact window bridged by a straight line, so that the impact's step does
     not ring through the filter) is filtered forwards and backwards by a Butterworth low-pass of order 4 at the
     cut-off `cutoff` (scipy.signal.butter + sosfiltfilt): no phase shift, and |H|^2 = 1 / (1 + (f/fc)^8), so
     content at 2 fc passes with 0.4% of its amplitude.
  4. Noise. The residual p - p_lowpass, taken at the samples the run wrote and each weighted by the time it stands
     for (half the interval to either neighbour), RMS over the noise window: from the latest wetting of the probe in
     any run to the earliest end, less the impact windows of all runs, the same for every run. Divided by rho g H.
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
IMPACT_LEVEL = 3.0  # a pressure above this many rho g H at a wall is an impact (docs/compare.md#metrics)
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
    sample on (no wetting impact) or never wet."""
    wet = np.abs(p) > WET_FRACTION * scale
    if not wet.any() or wet[0]:
        return None
    return float(t[np.argmax(wet)])


def merge(windows):
    """Overlapping (a, b) intervals merged, in time order."""
    out = []
    for a, b in sorted(windows):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def impact_windows(t, p, scale, duration, quiet, level=IMPACT_LEVEL):
    """The impact windows of one probe signal. The wetting impact of a probe dry at the start: [t_wet, t_wet +
    duration]. A later impact: a sample above `level` x `scale` (a pressure no gravity-driven flow puts on a
    wall: docs/compare.md#metrics) with no such sample in the `quiet` seconds before it, the probe's onset of an event
    out of a quiet state; its window runs from duration/2 before to duration after it. Ringing that stays above the
    level after a window has closed is not a new impact: it is noise."""
    windows = []
    previous = -np.inf
    t_wet = wetting_time(t, p, scale)
    if t_wet is not None:
        windows.append((t_wet, t_wet + duration))
        previous = t_wet
    for tk in t[p > level * scale]:
        tk = float(tk)
        if tk - previous >= quiet and not any(a < tk < b for a, b in windows):
            windows.append((tk - 0.5 * duration, tk + duration))
        previous = tk
    return merge(windows)


def inside(t, windows):
    """Mask of the times t inside any of the (a, b) windows (open intervals)."""
    mask = np.zeros(len(t), dtype=bool)
    for a, b in windows:
        mask |= (t > a) & (t < b)
    return mask


def crossing_time(t, p, level):
    """The first time the piecewise-linear signal through (t, p) reaches `level` (p[0] below it)."""
    k = int(np.argmax(p >= level))
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - p[k - 1]) / (p[k] - p[k - 1]) * (t[k] - t[k - 1]))


def impact_scores(t, p, window):
    """Peak (Pa), rise time (s) and impulse (Pa s) of one impact window (a, b), all measured from p_0, the pressure
    of the last sample before the window (0 for a probe wetted by the impact): the largest pressure; the time from
    p_0 + 10% to p_0 + 90% of the rise to the peak (crossings interpolated between samples, so that a rise within one
    step reads as a fraction of it); and the integral of p - p_0 over the window (trapezoidal)."""
    a, b = window
    k = np.flatnonzero((t >= a) & (t <= b))
    if k.size == 0:
        return None
    peak_at = int(k[np.argmax(p[k])])
    before = max(int(k[0]) - 1, 0)
    p0 = float(p[before]) if k[0] > 0 else 0.0
    edge = slice(before, peak_at + 1)
    excess = p[edge] - p0
    top = float(p[peak_at]) - p0
    rise = crossing_time(t[edge], excess, 0.9 * top) - crossing_time(t[edge], excess, 0.1 * top)
    return {"start_s": a, "end_s": b, "peak_pa": float(p[peak_at]), "peak_time_s": float(t[peak_at]),
            "rise_time_s": rise, "impulse_pa_s": float(np.trapz(p[k] - p0, t[k]))}


def bridged(t, p, windows):
    """p with the samples inside the windows replaced by straight lines between the samples outside them."""
    out = p.copy()
    hidden = inside(t, windows)
    if hidden.any() and not hidden.all():
        out[hidden] = np.interp(t[hidden], t[~hidden], p[~hidden])
    return out


def lowpass(t, p, cutoff, rate, windows=()):
    """The zero-phase Butterworth low-pass of p(t) at `cutoff` Hz, computed on the uniform grid of `rate` Hz from
    t[0] to t[-1] (p interpolated linearly onto it, the impact `windows` bridged) and returned at the times t."""
    grid = np.arange(t[0], t[-1], 1.0 / rate)
    if len(grid) < 4 * FILTER_ORDER:
        return np.full_like(p, np.mean(p))
    sos = signal.butter(FILTER_ORDER, cutoff, btype="low", fs=rate, output="sos")
    smooth = signal.sosfiltfilt(sos, np.interp(grid, t, bridged(t, p, windows)))
    return np.interp(t, grid, smooth)


def weighted_rms(t, r, keep):
    """RMS of r over the samples where `keep`, each weighted by the time it stands for (computed over all samples, so
    that a sample next to an excluded window stands for its own interval only)."""
    if keep.sum() < 2:
        return float("nan")
    w = sample_weights(t)[keep]
    return float(np.sqrt(np.sum(w * r[keep] ** 2) / np.sum(w)))


def temporal_metrics(series, scale, cutoff, impact_duration, impact_level=IMPACT_LEVEL):
    """For several runs' probe series [(t, {probe: p}), ...]: per run {"temporal_noise": {probe: noise / scale},
    "impacts": {probe: [scores of each impact window]}}, and the definitions used (common rate, noise windows)."""
    rate = max(sampling_rate(t) for t, _ in series)
    end = min(t[-1] for t, _ in series)
    results = [{"temporal_noise": {}, "impacts": {}} for _ in series]
    noise_windows = {}
    for name in series[0][1]:
        # Events closer than one period of the cut-off are one event for the low-pass: that is the quiet time.
        own = [impact_windows(t, probes[name], scale, impact_duration, 1.0 / cutoff, impact_level)
               for t, probes in series]
        # The noise is measured from the latest wetting (a dry probe has no noise to measure) to the end.
        wet = [wetting_time(t, probes[name], scale) for t, probes in series]
        start = max([t[0] for t, _ in series] + [w for w in wet if w is not None])
        # Every run is measured over the same time: outside the impact windows of all runs.
        excluded = merge([w for windows in own for w in windows])
        for result, (t, probes), windows in zip(results, series, own):
            p = probes[name]
            base = lowpass(t, p, cutoff, rate, windows)
            scores = [impact_scores(t, p, w) for w in windows]
            result["impacts"][name] = [sc for sc in scores if sc is not None]
            keep = (t >= start) & (t <= end) & ~inside(t, excluded)
            result["temporal_noise"][name] = weighted_rms(t, p - base, keep) / scale
        measured = end - start - sum(min(b, end) - max(a, start) for a, b in excluded if b > start and a < end)
        noise_windows[name] = {"from_s": start, "to_s": end, "excluded_s": [list(w) for w in excluded],
                               "duration_s": measured}
    return results, {"common_rate_hz": rate, "noise_windows_s": noise_windows}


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
