"""The lattice factor of isph's Laplacian / viscous operator (book eqs. 1-7, 1-8) in 2D.

On an infinite square lattice of spacing dx, sum_j 2 V_j (f_i - f_j) F_ij with F_ij = r_ij W'(r_ij) / (r_ij^2 +
eta^2), eta^2 = 0.01 h^2 (src/operators/sph_operators.hpp), returns c lap(f) for every quadratic f, with

    c = -(1/2) sum_k dx^2 r_k W'(r_k) r_k^2 / (r_k^2 + eta^2)   over the lattice vectors r_k != 0.

c depends on h/dx but not on dx, so it is an error that refinement at fixed h/dx does not remove.
tests/test_operators.cpp computes the same sum in C++ for the kernels of src/kernels/kernel.hpp.
"""
import numpy as np

KERNELS = ("wendland_c2", "cubic_spline", "quintic_spline")


def kernel_derivative(kind, r, h):
    """dW/dr of the 2D kernels of src/kernels/kernel.hpp (same normalisation)."""
    q = np.asarray(r, dtype=float) / h
    if kind == "wendland_c2":
        a = 7.0 / (4.0 * np.pi * h * h)
        return np.where(q < 2.0, -5.0 * a * q * (1.0 - 0.5 * q) ** 3, 0.0) / h
    if kind == "cubic_spline":
        a = 10.0 / (7.0 * np.pi * h * h)
        inner = -3.0 * q + 2.25 * q * q
        outer = -0.75 * (2.0 - q) ** 2
        return a * np.where(q < 1.0, inner, np.where(q < 2.0, outer, 0.0)) / h
    if kind == "quintic_spline":
        a = 7.0 / (478.0 * np.pi * h * h)
        d = -5.0 * np.where(q < 3.0, (3.0 - q) ** 4, 0.0)
        d += 30.0 * np.where(q < 2.0, (2.0 - q) ** 4, 0.0)
        d -= 75.0 * np.where(q < 1.0, (1.0 - q) ** 4, 0.0)
        return a * d / h
    raise ValueError(kind)


def laplacian_lattice_factor(kind, h_over_dx):
    h, dx = 1.0, 1.0 / h_over_dx
    support = 3.0 if kind == "quintic_spline" else 2.0
    n = int(np.ceil(support * h_over_dx)) + 1
    k = np.arange(-n, n + 1)
    x, y = np.meshgrid(k * dx, k * dx)
    r = np.hypot(x, y).ravel()
    r = r[(r > 0.0) & (r < support * h)]
    eta2 = 0.01 * h * h
    return float(-0.5 * np.sum(dx * dx * r * kernel_derivative(kind, r, h) * r * r / (r * r + eta2)))
