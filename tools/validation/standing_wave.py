"""Standing wave in a closed tank (cases/standing_wave.yaml): period and amplitude at the wall gauge x = 0 against
linear theory."""
import numpy as np

from . import energy, isph_io, reference

G = 9.81
DEPTH = 1.0          # still-water depth H (m)
LENGTH = 2.0         # tank length (m): the first mode cos(pi x) spans it
AMPLITUDE = 0.1      # initial surface elevation 0.1 cos(pi x) (m)
K = np.pi            # wavenumber (1/m): wavelength 2 m
NU = 1.0e-6          # kinematic viscosity of the case (m^2/s)
GAUGE = "x0"         # the gauge on the wall x = 0, an antinode of cos(pi x)
PERIODS = 3          # periods analysed


def linear_period():
    return reference.standing_wave_period(G, K, DEPTH)


def second_order_period():
    """The period to second order in the amplitude (reference.standing_wave_period_second_order): the reference
    for a wave of amplitude 0.1 m, whose finite height alone lengthens the period by 1.24%."""
    return reference.standing_wave_period_second_order(G, K, DEPTH, AMPLITUDE)


def linear_signal(t):
    """Linear theory at x = 0: A cos(omega t) exp(-2 nu k^2 t)."""
    omega = 2.0 * np.pi / linear_period()
    return AMPLITUDE * np.cos(omega * t) * reference.viscous_decay(t, NU, K)


def gauge_signal(directory, name=GAUGE):
    g = isph_io.gauges(directory)
    return g["time"], g[name] - DEPTH


def _harmonic_fit(t, e, omega, gamma=0.0):
    """Least-squares fit of c0 + exp(-gamma t) (a cos(omega t) + b sin(omega t)); returns (residual, c0, a, b)."""
    damp = np.exp(-gamma * t)
    basis = np.column_stack([np.ones_like(t), damp * np.cos(omega * t), damp * np.sin(omega * t)])
    coef, *_ = np.linalg.lstsq(basis, e, rcond=None)
    return float(np.sum((basis @ coef - e) ** 2)), coef[0], coef[1], coef[2]


def _refine(residual, grid, values):
    """The minimum of residual(x) by golden-section search between the neighbours of the best point of a scan."""
    k = int(np.argmin(values))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    phi = (np.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):
        a, b = hi - phi * (hi - lo), lo + phi * (hi - lo)
        if residual(a) < residual(b):
            hi = b
        else:
            lo = a
    return 0.5 * (lo + hi)


def fitted_period(t, e):
    """Period of the single harmonic (with a mean level) that fits the signal best in least squares: a scan of
    omega over +-20% of linear theory in steps of 1e-4, then a golden-section refinement."""
    omega0 = 2.0 * np.pi / linear_period()
    grid = omega0 * np.linspace(0.8, 1.2, 4001)
    res = [_harmonic_fit(t, e, w)[0] for w in grid]
    return 2.0 * np.pi / _refine(lambda w: _harmonic_fit(t, e, w)[0], grid, res)


def crossing_period(t, e):
    """Period from the zero crossings of the elevation: twice the mean spacing between the first and the last
    crossing (linear interpolation between samples)."""
    s = np.sign(e)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    tc = t[idx] - e[idx] * (t[idx + 1] - t[idx]) / (e[idx + 1] - e[idx])
    if len(tc) < 3:
        return float("nan"), tc
    return 2.0 * (tc[-1] - tc[0]) / (len(tc) - 1), tc


def decay_rate(t, e, period):
    """gamma of the best fit c0 + exp(-gamma t) (a cos + b sin)(2 pi t / period): scan of gamma in [-0.5, 0.5] 1/s
    in steps of 1e-4, then a golden-section refinement (the physical rate 2 nu k^2 = 2e-5 1/s is below the step)."""
    omega = 2.0 * np.pi / period
    gammas = np.linspace(-0.5, 0.5, 10001)
    res = [_harmonic_fit(t, e, omega, g)[0] for g in gammas]
    return float(_refine(lambda g: _harmonic_fit(t, e, omega, g)[0], gammas, res))


def wave_energy(directory, rho=1000.0, length=LENGTH):
    """(t, E) of every frame: the wave's energy per unit width, the fluid's kinetic energy plus
    (rho g / 2) int (eta - mean eta)^2 dx, eta the top of each column two particle spacings wide (its highest fluid
    centre + dx / 2). Unlike one mode's amplitude it is not moved by the exchange of energy between the modes of
    this steep wave (k a = 0.31); its rate scatters between round-off members about as much as the odd mode's
    (docs/theory.md, "The wave's energy"), so that scatter is the flow's, not the measure's."""
    dx = isph_io.config_number(directory, "particle_spacing")
    n_columns = int(round(length / (2.0 * dx)))
    times, energies = [], []
    for path in isph_io.frame_files(directory):
        f = isph_io.load_frame(path, ("position", "velocity", "kind", "mass"))
        fluid = f["kind"] == 0
        x = f["position"][fluid]
        kinetic, _ = energy.fluid_energy(directory, f)
        column = np.clip((x[:, 0] / (2.0 * dx)).astype(int), 0, n_columns - 1)
        top = np.full(n_columns, -np.inf)
        np.maximum.at(top, column, x[:, 1])
        eta = top + 0.5 * dx
        potential = 0.5 * rho * G * float(np.sum((eta - eta.mean()) ** 2)) * 2.0 * dx
        times.append(f["time"])
        energies.append(kinetic + potential)
    return np.array(times), np.array(energies)


def energy_decay_rate(t, energy):
    """The amplitude decay rate from the wave energy: E ~ exp(-2 gamma t), gamma = -(1/2) d ln E / dt by a least
    squares line through ln E (viscous theory: gamma = 2 nu k^2)."""
    return float(-0.5 * np.polyfit(t, np.log(energy), 1)[0])


def _per_period(t, e, period, n_periods=PERIODS):
    """Crest, trough, half height and first-harmonic amplitude in each window [(n-1) T, n T], with linear theory
    at the window's centre."""
    omega = 2.0 * np.pi / period
    rows = []
    for n in range(n_periods):
        m = (t >= n * period - 1e-12) & (t <= (n + 1) * period + 1e-12)
        _, _, a, b = _harmonic_fit(t[m], e[m], omega)
        t_mid = (n + 0.5) * period
        rows.append({"n": n + 1,
                     "crest": float(e[m].max()), "trough": float(e[m].min()),
                     "half_height": float(0.5 * (e[m].max() - e[m].min())),
                     "harmonic": float(np.hypot(a, b)),
                     "theory": float(AMPLITUDE * reference.viscous_decay(t_mid, NU, K))})
    return rows


def analyse(directory):
    """Period and amplitudes of the gauge at x = 0, and of the odd-mode signal (eta(0) - eta(1)) / 2 (the gauges
    at the wall and at the centre: the half difference cancels the mean level and the even modes cos(2 pi x), ...,
    and keeps the first mode cos(pi x))."""
    t, e = gauge_signal(directory)
    T0 = linear_period()
    window = t <= PERIODS * T0 + 1e-12
    T_fit = fitted_period(t[window], e[window])
    T_cross, crossings = crossing_period(t[window], e[window])
    g = isph_io.gauges(directory)
    odd = 0.5 * (g["x0"] - g["x1"])
    T_odd = fitted_period(t[window], odd[window])
    span = t <= PERIODS * T_odd + 1e-12
    return {"T0": T0, "T_fit": T_fit, "T_cross": T_cross, "crossings": crossings.tolist(),
            "period_error": T_fit / T0 - 1.0, "periods": _per_period(t, e, T_fit),
            "gamma_viscous": 2.0 * NU * K ** 2,
            "odd": {"T_fit": T_odd, "periods": _per_period(t, odd, T_odd),
                    "gamma": decay_rate(t[span], odd[span], T_odd)}}
