"""Reference solutions of the validation cases (docs/validation.md).

Channel flows: the series solutions of Morris, Fox & Zhu (1997, J. Comput. Phys. 136:214-226, eqs. 21 and 22) for
plates at y = 0 and y = L. Standing wave: linear theory (Lamb, Hydrodynamics, sections 227 and 348). Hydrostatic
tank: p = rho g (H - y).
"""
import numpy as np

# Series terms: the n-th Poiseuille term decays like exp(-(2n+1)^2 pi^2 nu t / L^2) and falls as (2n+1)^-3, so
# 2000 terms make the truncation error of the sum far below 1e-12 of the steady profile even at t = 0; the Couette
# series at t = 0 converges only like 1/n, which is why t = 0 is never evaluated.
N_TERMS = 2000


def poiseuille(y, t, F, nu, L, n_terms=N_TERMS):
    """Velocity v(y, t) of plane Poiseuille flow started from rest by the body force F (Morris et al. eq. 21)."""
    y = np.asarray(y, dtype=float)
    v = F / (2.0 * nu) * y * (L - y)
    for n in range(n_terms):
        m = 2 * n + 1
        v = v - 4.0 * F * L ** 2 / (nu * np.pi ** 3 * m ** 3) * np.sin(m * np.pi * y / L) * \
            np.exp(-(m ** 2) * np.pi ** 2 * nu * t / L ** 2)
    return v


def couette(y, t, v0, nu, L, n_terms=N_TERMS):
    """Velocity v(y, t) of Couette flow, upper plate (y = L) started impulsively at v0 (Morris et al. eq. 22)."""
    y = np.asarray(y, dtype=float)
    v = v0 * y / L
    for n in range(1, n_terms + 1):
        v = v + 2.0 * v0 / (n * np.pi) * (-1) ** n * np.sin(n * np.pi * y / L) * \
            np.exp(-nu * n ** 2 * np.pi ** 2 * t / L ** 2)
    return v


def standing_wave_period(g, k, depth):
    """Linear period 2 pi / omega with omega^2 = g k tanh(k H)."""
    return 2.0 * np.pi / np.sqrt(g * k * np.tanh(k * depth))


def standing_wave_period_second_order(g, k, depth, amplitude):
    """Period of a standing wave of amplitude a to second order in ka (Tadjbakhsh & Keller 1960, J. Fluid Mech.
    9:442): omega = omega0 [1 + (ka)^2 (9 s^-4 - 12 s^-2 - 3 - 2 s^2) / 64], s = tanh(k H). In deep water the
    correction is -(ka)^2 / 8: a finite standing wave is slower than the linear one (+1.24% in period for
    ka = 0.1 pi, the case's amplitude)."""
    s = np.tanh(k * depth)
    correction = (k * amplitude) ** 2 * (9.0 / s ** 4 - 12.0 / s ** 2 - 3.0 - 2.0 * s ** 2) / 64.0
    return standing_wave_period(g, k, depth) / (1.0 + correction)


def viscous_decay(t, nu, k):
    """Amplitude factor exp(-2 nu k^2 t) of a standing wave in a viscous fluid (Lamb section 348)."""
    return np.exp(-2.0 * nu * k ** 2 * np.asarray(t, dtype=float))


def hydrostatic_pressure(y, rho, g, depth):
    return rho * g * (depth - np.asarray(y, dtype=float))
