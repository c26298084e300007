#pragma once
// Sums of kernel quantities over an infinite regular lattice of spacing dx (cubic cells, one particle of volume
// dx^Dim per site): the values the SPH sums take in the interior of freshly generated fluid. They are the
// references against which the schemes measure particle disorder (the kernel sum C0) and normalise operators
// (the lattice factor of the Laplacian (1-8), the scale of a PPE row), and what the operator tests compare with.
#include <array>
#include <cmath>

#include "core/vec.hpp"
#include "kernels/kernel.hpp"
#include "operators/sph_operators.hpp"

namespace isph {

/// Call f(r) for every lattice vector r = k dx, k a non-zero integer vector, with |r| inside the kernel support:
/// the neighbours of a particle on the infinite lattice, enumerated without any neighbour search.
template <int Dim, class F>
void for_each_lattice_vector(const Kernel<Dim>& kernel, double dx, F&& f) {
  const int n = static_cast<int>(std::ceil(kernel.support_radius() / dx));
  std::array<int, Dim> k;
  k.fill(-n);
  while (true) {
    Vec<Dim> r;
    bool zero = true;
    for (int d = 0; d < Dim; ++d) {
      r[d] = k[d] * dx;
      zero &= k[d] == 0;
    }
    if (!zero && r.norm() < kernel.support_radius()) f(r);
    int d = 0;
    while (d < Dim && ++k[d] > n) {
      k[d] = -n;
      ++d;
    }
    if (d == Dim) break;
  }
}

/// The kernel sum C0 = V (W(0) + sum_k W(|r_k|)) of a lattice site: the value of C_i = sum_j V_j W_ij (self
/// included) in undisturbed fluid. Its deviation from 1 is the lattice error of the kernel's normalisation.
template <int Dim>
double lattice_kernel_sum(const Kernel<Dim>& kernel, double dx) {
  const double v = std::pow(dx, Dim);
  double c = v * kernel.value(0.0);
  for_each_lattice_vector(kernel, dx, [&](const Vec<Dim>& r) { c += v * kernel.value(r.norm()); });
  return c;
}

/// The diagonal m of the moment matrix on the lattice, M = m I (cubic symmetry makes it isotropic):
/// m = -sum_k V W'(r)/r r_x^2. Its deviation from 1 is the lattice-sum error of the kernel's second moment.
template <int Dim>
double lattice_moment(const Kernel<Dim>& kernel, double dx) {
  double m = 0.0;
  for_each_lattice_vector(kernel, dx, [&](const Vec<Dim>& r) {
    m -= std::pow(dx, Dim) * kernel.derivative(r.norm()) / r.norm() * r[0] * r[0];
  });
  return m;
}

/// The factor c with which the Laplacian (1-8) reproduces the Laplacian of a quadratic on the lattice:
/// c = -(1/Dim) sum_k V F(r) r^2, F = r W'(r) / (r^2 + eta^2).
template <int Dim>
double lattice_laplacian_factor(const Kernel<Dim>& kernel, double dx) {
  const double eta2 = laplacian_eta2(kernel.h());
  double c = 0.0;
  for_each_lattice_vector(kernel, dx, [&](const Vec<Dim>& r) {
    const double rr = r.squaredNorm();
    c -= std::pow(dx, Dim) * (std::sqrt(rr) * kernel.derivative(std::sqrt(rr)) / (rr + eta2)) * rr / Dim;
  });
  return c;
}

/// The diagonal sum_k w_k, w = -2 V F(r), of a Laplacian (1-8) row on the lattice.
template <int Dim>
double lattice_laplacian_diagonal(const Kernel<Dim>& kernel, double dx) {
  const double eta2 = laplacian_eta2(kernel.h());
  double d = 0.0;
  for_each_lattice_vector(kernel, dx, [&](const Vec<Dim>& r) {
    const double rr = r.squaredNorm();
    d -= 2.0 * std::pow(dx, Dim) * std::sqrt(rr) * kernel.derivative(std::sqrt(rr)) / (rr + eta2);
  });
  return d;
}

}  // namespace isph
