// Smoothing kernels (src/kernels/kernel.hpp): normalisation, derivative, gradient and compact support of the
// Wendland C2, cubic B-spline and quintic spline kernels in 2D and 3D.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <ios>
#include <random>
#include <string>

#include "core/error.hpp"
#include "kernels/kernel.hpp"

namespace {

using isph::Kernel;
using isph::KernelType;
using isph::Vec;

constexpr std::array<KernelType, 3> all_types = {KernelType::wendland_c2, KernelType::cubic_spline,
                                                 KernelType::quintic_spline};

// A smoothing length that is not 1 and not a power of two, so that a wrong power of h in the normalisation
// a_d / h^Dim (or in dW/dr) cannot cancel out.
constexpr double test_h = 0.037;

/// Integral of W over R^Dim in spherical shells, int_0^R W(r) S_Dim r^(Dim-1) dr with S_2 = 2 pi, S_3 = 4 pi.
/// Every kernel is a polynomial in q on each interval [k, k+1) (breaks at q = 1, 2, 3), of degree <= 5, so the
/// integrand has degree <= 7 per interval and an 8-point Gauss-Legendre rule per interval is exact: the result
/// equals the true integral to rounding.
template <int Dim>
double radial_integral(const Kernel<Dim>& kernel) {
  static const double nodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                  0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double weights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double h = kernel.h();
  const double shell = Dim == 2 ? 2.0 * M_PI : 4.0 * M_PI;
  const int n_intervals = static_cast<int>(std::lround(kernel.support_radius() / h));
  double sum = 0.0;
  for (int k = 0; k < n_intervals; ++k) {
    const double a = k * h, b = (k + 1) * h;
    for (int g = 0; g < 8; ++g) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * nodes[g];
      sum += 0.5 * (b - a) * weights[g] * kernel.value(r) * shell * std::pow(r, Dim - 1);
    }
  }
  return sum;
}

/// Integral of W over a Cartesian grid of cells of width `cell` (midpoint rule), covering the support. Unlike the
/// radial rule this exercises value() as a function of position, the way SPH sums use it.
template <int Dim>
double cartesian_midpoint_integral(const Kernel<Dim>& kernel, double cell) {
  const double radius = kernel.support_radius();
  const int n = static_cast<int>(std::ceil(radius / cell));
  double sum = 0.0;
  std::array<int, Dim> k;
  k.fill(-n);
  while (true) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = (k[d] + 0.5) * cell;
    sum += kernel.value(x.norm());
    int d = 0;
    while (d < Dim && ++k[d] >= n) {
      k[d] = -n;
      ++d;
    }
    if (d == Dim) break;
  }
  return sum * std::pow(cell, Dim);
}

template <int Dim>
void check_normalisation(KernelType type) {
  const Kernel<Dim> kernel(type, test_h);
  INFO("kernel " << isph::kernel_type_name(type) << ", dimension " << Dim);
  // Exact quadrature: only rounding (1e-15 per term, a few dozen terms) separates the result from 1.
  CHECK(radial_integral(kernel) == Approx(1.0).epsilon(1e-12));
  // Midpoint rule with h/20 cells: the lattice sum of a smooth compactly supported function converges faster than
  // any fixed power of the cell size allowed by its smoothness (the kernels are C2 or smoother); measured errors
  // are below 1e-8 for all three kernels (for the correct constants). 1e-6 leaves a margin of 100 while still
  // catching a wrong normalisation constant, or a wrong power of h, by orders of magnitude.
  CHECK(cartesian_midpoint_integral(kernel, test_h / 20.0) == Approx(1.0).epsilon(1e-6));
}

template <int Dim>
void check_derivative_against_finite_difference(KernelType type) {
  const Kernel<Dim> kernel(type, test_h);
  INFO("kernel " << isph::kernel_type_name(type) << ", dimension " << Dim);
  // Central difference with step delta: truncation error delta^2/6 max|W'''| ~ (delta/h)^2 W(0)/h and rounding
  // error eps W(0)/delta. With delta = 1e-5 h both are below 1e-10 W(0)/h; the tolerance 1e-7 W(0)/h is far above
  // them and far below the size of any wrong coefficient. The kernels are C1 (in fact C2) at the breaks q = 1, 2,
  // so the difference is valid there too.
  const double delta = 1e-5 * test_h;
  const double scale = kernel.value(0.0) / test_h;
  const double radius = kernel.support_radius();
  for (int k = 1; k < 300; ++k) {
    const double r = radius * k / 300.0;
    const double fd = (kernel.value(r + delta) - kernel.value(r - delta)) / (2.0 * delta);
    INFO("q = " << r / test_h);
    CHECK(std::abs(kernel.derivative(r) - fd) <= 1e-7 * scale);
  }
}

template <int Dim>
void check_gradient(KernelType type) {
  const Kernel<Dim> kernel(type, test_h);
  INFO("kernel " << isph::kernel_type_name(type) << ", dimension " << Dim);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double radius = kernel.support_radius();
  const double scale = kernel.value(0.0) / test_h;
  int checked = 0;
  while (checked < 200) {
    Vec<Dim> r_ij;
    for (int d = 0; d < Dim; ++d) r_ij[d] = uniform(rng) * radius;
    const double r = r_ij.norm();
    if (!(r > 1e-3 * test_h && r < radius)) continue;
    ++checked;
    const Vec<Dim> grad = kernel.gradient(r_ij, r);
    INFO("r_ij = " << r_ij.transpose());
    // Magnitude |dW/dr| and direction -r_ij / r (W decreases away from the centre), to rounding.
    CHECK(grad.norm() == Approx(std::abs(kernel.derivative(r))).epsilon(1e-12).margin(1e-14 * scale));
    if (grad.norm() > 1e-10 * scale) CHECK(grad.dot(r_ij) / (grad.norm() * r) == Approx(-1.0).epsilon(1e-12));
    // Antisymmetry: grad_j W_ji = -grad_i W_ij, which gives momentum conservation in pairwise sums.
    const Vec<Dim> back = kernel.gradient(-r_ij, r);
    CHECK((grad + back).norm() <= 1e-14 * scale);
    // Component-wise central difference of W(|x|) at x = r_ij (tolerance as for the derivative check).
    const double delta = 1e-5 * test_h;
    for (int d = 0; d < Dim; ++d) {
      Vec<Dim> plus = r_ij, minus = r_ij;
      plus[d] += delta;
      minus[d] -= delta;
      const double fd = (kernel.value(plus.norm()) - kernel.value(minus.norm())) / (2.0 * delta);
      CHECK(std::abs(grad[d] - fd) <= 1e-7 * scale);
    }
  }
}

template <int Dim>
void check_compact_support_and_monotonicity(KernelType type) {
  INFO("kernel " << isph::kernel_type_name(type) << ", dimension " << Dim);
  // Several smoothing lengths, including the h = h_over_dx * dx values of typical cases, because whether q = r/h
  // rounds to just below the support in units of h depends on h.
  for (double h : {test_h, 1.0, 0.013, 1.3 * 0.01, 1.3 * 0.005, 1.5 * 0.02, 0.1}) {
    const Kernel<Dim> kernel(type, h);
    const double radius = kernel.support_radius();
    INFO("h = " << h << ", support radius " << radius);
    CHECK(radius == Approx(Kernel<Dim>::support_in_h(type) * h).epsilon(1e-15));
    // Exactly zero, not merely small: neighbour lists stop at the support radius, so a non-zero tail would be a
    // truncated kernel. (r = radius itself is checked by the known-bug test case below.)
    for (double r : {std::nextafter(radius, 2.0 * radius), 1.0001 * radius, 2.0 * radius, 1e6 * radius}) {
      INFO("r / radius = " << r / radius);
      CHECK(kernel.value(r) == 0.0);
      CHECK(kernel.derivative(r) == 0.0);
    }
  }
  const Kernel<Dim> kernel(type, test_h);
  const double radius = kernel.support_radius();
  // W >= 0 and dW/dr <= 0 across the support, sampled finely; W(0) > 0 and W'(0) = 0 (smooth peak).
  CHECK(kernel.value(0.0) > 0.0);
  CHECK(std::abs(kernel.derivative(0.0)) <= 1e-12 * kernel.value(0.0) / test_h);
  double previous = kernel.value(0.0);
  for (int k = 1; k <= 3000; ++k) {
    const double r = radius * k / 3000.0;
    const double w = kernel.value(r);
    INFO("q = " << r / test_h);
    CHECK(kernel.derivative(r) <= 0.0);
    CHECK(w >= 0.0);
    CHECK(w <= previous);
    previous = w;
  }
  // Just inside the support the kernel is positive (the support is not shorter than advertised).
  CHECK(kernel.value(0.999 * radius) > 0.0);
  CHECK(kernel.derivative(0.999 * radius) < 0.0);
}

}  // namespace

TEST_CASE("kernel integrates to one over its support", "[kernels]") {
  for (KernelType type : all_types) check_normalisation<2>(type);
  check_normalisation<3>(KernelType::wendland_c2);
  check_normalisation<3>(KernelType::cubic_spline);
}

// The 3D quintic constant found in the literature, 3/(359 pi), is wrong: int_0^3 [(3-q)^5 - 6(2-q)^5 + 15(1-q)^5]
// 4 pi q^2 dq = 120 pi, so the constant is 1/(120 pi); with 3/(359 pi) the kernel integrates to 1.00279.
TEST_CASE("quintic spline in 3D integrates to one", "[kernels]") { check_normalisation<3>(KernelType::quintic_spline); }

TEST_CASE("kernel derivative matches a central difference of the value", "[kernels]") {
  for (KernelType type : all_types) {
    check_derivative_against_finite_difference<2>(type);
    check_derivative_against_finite_difference<3>(type);
  }
}

TEST_CASE("kernel gradient points towards the centre with magnitude |dW/dr|", "[kernels]") {
  for (KernelType type : all_types) {
    check_gradient<2>(type);
    check_gradient<3>(type);
  }
}

TEST_CASE("kernel vanishes at and beyond the support radius and decreases inside it", "[kernels]") {
  for (KernelType type : all_types) {
    check_compact_support_and_monotonicity<2>(type);
    check_compact_support_and_monotonicity<3>(type);
  }
}

// A support test on q = r * (1/h) >= 2 would let 2h * (1/h) round to just below 2 for about 15% of smoothing
// lengths (e.g. h = 0.013) and return tiny non-zero values at the support radius; the kernel compares r itself.
TEST_CASE("kernel is exactly zero at the support radius", "[kernels]") {
  const double h = 0.013;
  for (KernelType type : {KernelType::wendland_c2, KernelType::cubic_spline}) {
    const Kernel<2> kernel(type, h);
    const double radius = kernel.support_radius();
    INFO("kernel " << isph::kernel_type_name(type) << ": W(R) = " << std::scientific << kernel.value(radius)
                   << ", dW/dr(R) = " << kernel.derivative(radius));
    CHECK(kernel.value(kernel.support_radius()) == 0.0);
    CHECK(kernel.derivative(kernel.support_radius()) == 0.0);
  }
}

TEST_CASE("kernel type names parse and print back", "[kernels]") {
  for (KernelType type : all_types) CHECK(isph::parse_kernel_type(isph::kernel_type_name(type)) == type);
  CHECK_THROWS_AS(isph::parse_kernel_type("gaussian"), isph::InputError);
  CHECK_THROWS_AS(Kernel<2>(KernelType::wendland_c2, 0.0), isph::InternalError);
  CHECK_THROWS_AS(Kernel<3>(KernelType::wendland_c2, -1.0), isph::InternalError);
}
