// SPH operators built from the pair geometry of src/operators/sph_operators.hpp, with its sign conventions:
//   gradient (difference form, Bonet & Lok correction)  grad(f)_i = L_i sum_j V_j (f_j - f_i) grad_i W_ij
//   Laplacian (1-8)                                      lap(f)_i  = sum_j 2 V_j (f_i - f_j) F_ij,  F_ij < 0
//   divergence (1-9)                                     div(u)_i  = sum_j V_j (u_j - u_i) . grad_i W_ij
// Exactness for polynomial fields is checked on interior particles of a regular lattice (label "unit"); orders of
// convergence for smooth fields on periodic boxes at three resolutions are tagged [convergence].
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "geometry/scene.hpp"
#include "operators/lattice_sums.hpp"
#include "operators/sph_operators.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::Mat;
using isph::PairGeometry;
using isph::ParticleSystem;
using isph::Vec;

/// A number in YAML with all its digits (std::to_string keeps 6 decimals: 1/24 would become 0.041667, and a unit
/// box would hold 23 particles per side instead of 24).
std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

template <int Dim>
std::string vector_text(double v) {
  std::string s = "[";
  for (int d = 0; d < Dim; ++d) s += (d ? ", " : "") + number_text(v);
  return s + "]";
}

/// A block of fluid [0, extent]^Dim on a regular lattice of spacing dx, no walls. With `periodic` the domain is the
/// block itself and every axis is periodic, so that every particle has a full support.
template <int Dim>
ParticleSystem<Dim> make_block(double extent, double dx, bool periodic) {
  std::string text = "name: block\ndimension: " + std::to_string(Dim) + "\nparticle_spacing: " + number_text(dx) +
                     "\ntime: {end: 1.0}\n";
  if (periodic) {
    text += "domain: {min: " + vector_text<Dim>(0.0) + ", max: " + vector_text<Dim>(extent) + "}\n";
    text += std::string("periodic: ") + (Dim == 2 ? "[true, true]" : "[true, true, true]") + "\n";
  }
  text +=
      "geometry:\n  - {type: fluid_box, min: " + vector_text<Dim>(0.0) + ", max: " + vector_text<Dim>(extent) + "}\n";
  const isph::Case c = isph::read_case_text(text, "block.yaml");
  ParticleSystem<Dim> s(c, isph::build_scene<Dim>(c));
  s.update_neighbours(0);
  return s;
}

/// Owned particles more than two support radii from every face of the block [0, extent]^Dim: their supports, and
/// those of all their neighbours, are full.
template <int Dim>
std::vector<std::size_t> interior_particles(const ParticleSystem<Dim>& s, double extent) {
  const double margin = 2.0 * s.kernel.support_radius();
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const Vec<Dim>& x = s.particles.position[i];
    if ((x.array() > margin).all() && (x.array() < extent - margin).all()) out.push_back(i);
  }
  return out;
}

template <int Dim>
std::vector<double> sample(const ParticleSystem<Dim>& s, const std::function<double(const Vec<Dim>&)>& f) {
  std::vector<double> v(s.particles.size());
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = f(s.particles.position[j]);
  return v;
}

template <int Dim>
std::vector<Vec<Dim>> sample_vector(const ParticleSystem<Dim>& s, const std::function<Vec<Dim>(const Vec<Dim>&)>& u) {
  std::vector<Vec<Dim>> v(s.particles.size());
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = u(s.particles.position[j]);
  return v;
}

/// Moment matrix M_i = sum_j V_j grad_i W_ij (r_j - r_i)^T.
template <int Dim>
Mat<Dim> moment_matrix(const ParticleSystem<Dim>& s, std::size_t i) {
  Mat<Dim> m = Mat<Dim>::Zero();
  for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
    const std::int32_t j = s.neighbours().index[k];
    const PairGeometry<Dim> pair(s.kernel, s.particles.position[i], s.particles.position[j]);
    m -= s.volume(j) * pair.grad * pair.r_ij.transpose();
  }
  return m;
}

/// sum_j V_j (f_j - f_i) grad_i W_ij, multiplied by L_i when `corrected`.
template <int Dim>
Vec<Dim> gradient(const ParticleSystem<Dim>& s, const std::vector<double>& f, std::size_t i, bool corrected) {
  Vec<Dim> g = Vec<Dim>::Zero();
  for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
    const std::int32_t j = s.neighbours().index[k];
    const PairGeometry<Dim> pair(s.kernel, s.particles.position[i], s.particles.position[j]);
    g += s.volume(j) * (f[j] - f[i]) * pair.grad;
  }
  return corrected ? Vec<Dim>(isph::gradient_correction<Dim>(moment_matrix(s, i)) * g) : g;
}

/// Laplacian (1-8): sum_j 2 V_j (f_i - f_j) F_ij.
template <int Dim>
double laplacian(const ParticleSystem<Dim>& s, const std::vector<double>& f, std::size_t i) {
  const double eta2 = isph::laplacian_eta2(s.kernel.h());
  double lap = 0.0;
  for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
    const std::int32_t j = s.neighbours().index[k];
    const PairGeometry<Dim> pair(s.kernel, s.particles.position[i], s.particles.position[j]);
    lap += 2.0 * s.volume(j) * (f[i] - f[j]) * pair.laplacian_factor(eta2);
  }
  return lap;
}

/// Divergence (1-9): sum_j V_j (u_j - u_i) . grad_i W_ij, with grad_i W_ij replaced by L_i grad_i W_ij when
/// `corrected`.
template <int Dim>
double divergence(const ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& u, std::size_t i, bool corrected) {
  const Mat<Dim> l = corrected ? isph::gradient_correction<Dim>(moment_matrix(s, i)) : Mat<Dim>::Identity();
  double div = 0.0;
  for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
    const std::int32_t j = s.neighbours().index[k];
    const PairGeometry<Dim> pair(s.kernel, s.particles.position[i], s.particles.position[j]);
    div += s.volume(j) * (u[j] - u[i]).dot(l * pair.grad);
  }
  return div;
}

// Lattice used by the exactness tests: h = 1.3 dx (default kernel), blocks large enough for hundreds of interior
// particles.
constexpr double block_2d = 1.0, dx_2d = 0.02;
constexpr double block_3d = 1.0, dx_3d = 0.05;

// for_each_lattice_vector, lattice_moment and lattice_laplacian_factor: src/operators/lattice_sums.hpp.
using isph::for_each_lattice_vector;
using isph::lattice_laplacian_factor;
using isph::lattice_moment;

template <int Dim>
Vec<Dim> linear_coefficients() {
  Vec<Dim> b;
  b[0] = 2.0;
  b[1] = -1.5;
  if (Dim == 3) b[2] = 0.7;
  return b;
}

template <int Dim>
void check_linear_gradient() {
  const double extent = Dim == 2 ? block_2d : block_3d;
  auto s = make_block<Dim>(extent, Dim == 2 ? dx_2d : dx_3d, false);
  const auto interior = interior_particles(s, extent);
  REQUIRE(interior.size() > 100);
  const double m = lattice_moment(s.kernel, s.dx);
  const Vec<Dim> b = linear_coefficients<Dim>();
  const auto f = sample<Dim>(s, [&](const Vec<Dim>& x) { return 0.3 + b.dot(x); });
  double worst_corrected = 0.0, worst_plain = 0.0, worst_plain_vs_lattice = 0.0;
  for (std::size_t i : interior) {
    const Vec<Dim> plain = gradient(s, f, i, false);
    worst_corrected = std::max(worst_corrected, (gradient(s, f, i, true) - b).norm() / b.norm());
    worst_plain = std::max(worst_plain, (plain - b).norm() / b.norm());
    worst_plain_vs_lattice = std::max(worst_plain_vs_lattice, (plain - m * b).norm() / b.norm());
  }
  std::printf(
      "dimension %d: linear gradient, max relative error corrected %.2e, uncorrected %.2e; lattice moment "
      "m = %.6f\n",
      Dim, worst_corrected, worst_plain, m);
  // Corrected: L_i M_i b = b exactly in exact arithmetic (the difference form annihilates constants and M_i is the
  // exact response to a linear field). Rounding: sums of ~20 (2D) / ~75 (3D) terms of size O(1) with cond(M) ~ 1
  // give ~1e-15 (measured 2e-15); 1e-10 is a safe bound that any wrong correction (errors of order |m - 1|,
  // 2e-2 here) fails by eight orders of magnitude.
  CHECK(worst_corrected < 1e-10);
  // Uncorrected: the result is M_i b = m b, with m the lattice sum above (computed without the neighbour list):
  // equal to rounding (bound 1e-10 as above).
  CHECK(worst_plain_vs_lattice < 1e-10);
  // ... and m itself is within 3% of 1: for Wendland C2 at h/dx = 1.3 the lattice underestimates the kernel's
  // second moment by 2.6% (2D) and 2.1% (3D). 3% is that bias with a margin; a wrong normalisation, derivative or
  // volume misses it by far more.
  CHECK(worst_plain < 0.03);
  CHECK(std::abs(m - 1.0) < 0.03);
}

}  // namespace

TEST_CASE("corrected SPH gradient is exact for a linear field; uncorrected within the lattice error", "[operators]") {
  check_linear_gradient<2>();
  check_linear_gradient<3>();
}

TEST_CASE("gradient correction inverts a well-conditioned moment matrix and blends to identity as support empties",
          "[operators]") {
  Mat<2> m;
  m << 1.1, 0.05, 0.05, 0.9;
  CHECK((isph::gradient_correction<2>(m) * m - Mat<2>::Identity()).norm() < 1e-14);
  // One eigenvalue below lambda_b = 0.2 (neighbours on one side only): exact inverse along the full direction,
  // f(0.1) = 1 + (1/0.2 - 1) 0.1/0.2 = 3 along the thin one.
  m << 1.0, 0.0, 0.0, 0.1;
  const Mat<2> l = isph::gradient_correction<2>(m);
  CHECK(l(0, 0) == Approx(1.0));
  CHECK(l(1, 1) == Approx(3.0));
  CHECK(std::abs(l(0, 1)) < 1e-14);
  CHECK((isph::gradient_correction<2>(m, 0.05) * m - Mat<2>::Identity()).norm() < 1e-14);
  // Continuous at lambda_b (1/lambda_b from both sides) and the identity for an empty direction (or a negative
  // eigenvalue of a degenerate support).
  for (const double eps : {1e-9, -1e-9}) {
    m << 1.0, 0.0, 0.0, 0.2 + eps;
    CHECK(isph::gradient_correction<2>(m)(1, 1) == Approx(5.0).epsilon(1e-6));
  }
  Mat<3> m3 = Mat<3>::Identity();
  m3(2, 2) = -0.01;
  CHECK((isph::gradient_correction<3>(m3) - Mat<3>::Identity()).norm() < 1e-14);
  // A rotated moment matrix gets the same blend in its own axes.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Mat<2> r;
  r << c, -s, s, c;
  m << 1.0, 0.0, 0.0, 0.1;
  CHECK((isph::gradient_correction<2>(Mat<2>(r * m * r.transpose())) - r * l * r.transpose()).norm() < 1e-13);
}

namespace {

template <int Dim>
void check_quadratic_laplacian() {
  const double extent = Dim == 2 ? block_2d : block_3d;
  auto s = make_block<Dim>(extent, Dim == 2 ? dx_2d : dx_3d, false);
  const auto interior = interior_particles(s, extent);
  REQUIRE(interior.size() > 100);
  // A general quadratic (cross terms and a linear part included): lap f = 2 (1 + 2) or 2 (1 + 2 + 1.5).
  const auto quadratic = [](const Vec<Dim>& x) {
    double f = 1.0 + 3.0 * x[0] - x[1] + x[0] * x[0] + 2.0 * x[1] * x[1] - 0.5 * x[0] * x[1];
    if (Dim == 3) f += 1.5 * x[2] * x[2] + x[1] * x[2] - 2.0 * x[2];
    return f;
  };
  const double exact = Dim == 2 ? 6.0 : 9.0;
  const double c = lattice_laplacian_factor(s.kernel, s.dx);
  const auto f = sample<Dim>(s, quadratic);
  const auto g = sample<Dim>(s, [](const Vec<Dim>& x) { return 1.0 - 2.0 * x[0] + 0.5 * x[Dim - 1]; });
  double lo = 1e300, hi = -1e300, worst_linear = 0.0;
  for (std::size_t i : interior) {
    const double lap = laplacian(s, f, i);
    lo = std::min(lo, lap);
    hi = std::max(hi, lap);
    worst_linear = std::max(worst_linear, std::abs(laplacian(s, g, i)));
  }
  std::printf(
      "dimension %d: Laplacian (1-8) of a quadratic, exact %.1f, SPH in [%.6f, %.6f], lattice factor "
      "c = %.6f; of a linear field max |lap| %.1e\n",
      Dim, exact, lo, hi, c, worst_linear);
  // The sign convention: with F_ij < 0, lap f > 0 for a convex f; a flipped sign gives about -exact.
  CHECK(lo > 0.0);
  // On the lattice the odd moments vanish by symmetry and the second moment is isotropic, so (1-8) returns
  // c lap f exactly, with c the lattice sum above (no neighbour list involved). Rounding of f_i - f_j (|f| ~ 10,
  // differences ~ dx) amplified by the operator's 1/dx^2 is ~1e-12 relative; bound 1e-9.
  CHECK(std::abs(lo - c * exact) < 1e-9 * exact);
  CHECK(std::abs(hi - c * exact) < 1e-9 * exact);
  // c is below 1: the eta^2 = 0.01 h^2 regularisation lowers the weights (by 1.7% at the nearest neighbours,
  // r = dx = h/1.3) and the lattice underestimates the second moment (see the gradient test). Measured c = 0.963
  // (2D) and 0.970 (3D); the band [0.95, 1) holds that with a margin and fails for any error of a few % in the
  // kernel, the volumes or F_ij.
  CHECK(c < 1.0);
  CHECK(c > 0.95);
  // A linear field: the first moment sum_j V_j F_ij r_ij vanishes on the lattice, so the result is rounding only
  // (|f| ~ 1, operator ~ 1/dx^2 ~ 2500 (2D) and 400 (3D): ~1e-12; bound 1e-8).
  CHECK(worst_linear < 1e-8);
}

template <int Dim>
void check_linear_divergence() {
  const double extent = Dim == 2 ? block_2d : block_3d;
  auto s = make_block<Dim>(extent, Dim == 2 ? dx_2d : dx_3d, false);
  const auto interior = interior_particles(s, extent);
  REQUIRE(interior.size() > 100);
  // u = A x + c with a non-symmetric A, trace 1.2 (2D) or 2.0 (3D).
  Mat<Dim> a = Mat<Dim>::Zero();
  a(0, 0) = 0.5;
  a(0, 1) = 2.0;
  a(1, 0) = -1.0;
  a(1, 1) = 0.7;
  if (Dim == 3) {
    a(2, 2) = 0.8;
    a(0, 2) = 0.3;
    a(2, 1) = -0.4;
  }
  const Vec<Dim> c = Vec<Dim>::Constant(0.25);
  const double exact = a.trace();
  const double m = lattice_moment(s.kernel, s.dx);
  const auto u = sample_vector<Dim>(s, [&](const Vec<Dim>& x) { return Vec<Dim>(a * x + c); });
  double worst_plain = 0.0, worst_plain_vs_lattice = 0.0, worst_corrected = 0.0;
  for (std::size_t i : interior) {
    const double plain = divergence(s, u, i, false);
    worst_plain = std::max(worst_plain, std::abs(plain - exact));
    worst_plain_vs_lattice = std::max(worst_plain_vs_lattice, std::abs(plain - m * exact));
    worst_corrected = std::max(worst_corrected, std::abs(divergence(s, u, i, true) - exact));
  }
  std::printf(
      "dimension %d: divergence (1-9) of a linear field, exact %.2f, max error uncorrected %.2e, corrected "
      "%.2e\n",
      Dim, exact, worst_plain, worst_corrected);
  // (1-9) gives trace(A M_i) = m trace(A) on the lattice (the off-diagonal A_ab meet zero off-diagonal moments):
  // to rounding (1e-10, as for the gradient). The error against trace(A) is then |m - 1| trace(A) < 3% trace(A)
  // (see the gradient test for m). With L_i it is trace(L_i A M_i) = trace(A) exactly.
  CHECK(worst_plain_vs_lattice < 1e-10 * a.norm());
  CHECK(worst_plain < 0.03 * std::abs(exact));
  CHECK(worst_corrected < 1e-10 * a.norm());
}

}  // namespace

TEST_CASE("Laplacian (1-8) of a quadratic field equals 2 Dim times its coefficients within the lattice bias",
          "[operators]") {
  check_quadratic_laplacian<2>();
  check_quadratic_laplacian<3>();
}

TEST_CASE("divergence (1-9) of a linear velocity field equals its trace", "[operators]") {
  check_linear_divergence<2>();
  check_linear_divergence<3>();
}

namespace {

/// The drift's remainder (pressure_solver.drift_remainder) of a uniform velocity gradient G on the lattice. The
/// drift maps the lattice by M = I + dt G, and a lattice mapped by M has the kernel sum C0 / det M up to the
/// lattice-sum error, and its first-order change is -m trace(dt G) (m = lattice_moment), so sum_j of
/// drift_remainder_pair should be C0 (1 / det M - 1) + m trace(dt G): for a traceless G positive for a strain
/// (det M = 1 - (dt s)^2: a straight step along a strain compresses) and negative for a rotation (det M = 1 +
/// (dt omega)^2: a straight step leaves the circle outwards); for a dilation it checks that the first-order term
/// is taken out.
template <int Dim>
void check_drift_remainder() {
  const double dx = 0.01, dt_rate = 0.05;  // dt s = dt omega = 0.05: a particle moves 0.05 of its distance
  // h = 3 dx: lattice sums close to their integrals. At the default h = 1.3 dx the lattice's own anisotropy
  // shows (the remainder is +17.5% of C0 (1 / det M - 1) for the strain and -3.6% for the rotation in 2D; 1.2%
  // and 0.2% at h = 2 dx): a property of the lattice sum, which the scheme's R_i carries as it is.
  const isph::Kernel<Dim> kernel(isph::KernelType::wendland_c2, 3.0 * dx);
  const double volume = std::pow(dx, Dim), c0 = isph::lattice_kernel_sum(kernel, dx);
  const double m = lattice_moment(kernel, dx);
  const Mat<Dim> dilation = dt_rate * Mat<Dim>::Identity();
  Mat<Dim> strain = Mat<Dim>::Zero(), rotation = Mat<Dim>::Zero();
  strain(0, 0) = dt_rate;
  strain(1, 1) = -dt_rate;
  rotation(0, 1) = -dt_rate;
  rotation(1, 0) = dt_rate;
  for (const Mat<Dim>& dt_gradient : {strain, rotation, dilation}) {
    double remainder = 0.0;
    for_each_lattice_vector(kernel, dx, [&](const Vec<Dim>& r) {
      const PairGeometry<Dim> pair(kernel, r, Vec<Dim>::Zero());
      remainder += isph::drift_remainder_pair(kernel, pair, volume, Vec<Dim>(dt_gradient * r));
    });
    const double expected =
        c0 * (1.0 / (Mat<Dim>::Identity() + dt_gradient).determinant() - 1.0) + m * dt_gradient.trace();
    std::printf("dimension %d: drift remainder %.6e, C0 (1 / det M - 1) + m trace(dt G) = %.6e\n", Dim, remainder,
                expected);
    // 1%: the lattice sum's error in C0 / det M at h = 3 dx, measured 0.13% (2D) and 0.24% (3D) for the strain,
    // 0.03% and 0.01% for the rotation, 0.54% and 0.14% for the dilation; a sign error would be 200% off, and the
    // dilation's first-order term left in some 1400%.
    CHECK(std::abs(remainder - expected) < 0.01 * std::abs(expected));
  }
}

}  // namespace

TEST_CASE("drift remainder of a uniform velocity gradient is the lattice's kernel-sum change under det(I + dt G)",
          "[operators]") {
  check_drift_remainder<2>();
  check_drift_remainder<3>();
}

// ---------------------------------------------------------------------------------------------------------------
// Convergence. Periodic unit boxes with periodic fields: no particle has a cut support, so the observed error is
// the interior truncation error. Resolutions dx = 1/n, 1/2n, 1/4n at fixed h/dx = 1.3 (default kernel).
// ---------------------------------------------------------------------------------------------------------------

namespace {

constexpr double two_pi = 2.0 * M_PI;

/// f = prod_d sin(2 pi x_d + phase_d), with its gradient and Laplacian.
template <int Dim>
double wave(const Vec<Dim>& x) {
  double f = 1.0;
  for (int d = 0; d < Dim; ++d) f *= std::sin(two_pi * x[d] + 0.3 + 0.4 * d);
  return f;
}

template <int Dim>
Vec<Dim> wave_gradient(const Vec<Dim>& x) {
  Vec<Dim> g;
  for (int a = 0; a < Dim; ++a) {
    g[a] = two_pi;
    for (int d = 0; d < Dim; ++d) {
      const double phase = two_pi * x[d] + 0.3 + 0.4 * d;
      g[a] *= d == a ? std::cos(phase) : std::sin(phase);
    }
  }
  return g;
}

template <int Dim>
double wave_laplacian(const Vec<Dim>& x) {
  return -Dim * two_pi * two_pi * wave<Dim>(x);
}

/// Move every owned particle by a uniform random offset of up to `fraction` dx per component (then the periodic
/// halo wraps them and builds ghosts from the moved positions).
template <int Dim>
void perturb(ParticleSystem<Dim>& s, double fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    for (int d = 0; d < Dim; ++d) s.particles.position[i][d] += fraction * s.dx * unit(rng);
  s.update_neighbours(1);
}

struct ConvergenceErrors {
  double gradient = 0.0;       ///< RMS |grad_sph f - grad f| / RMS |grad f|, corrected gradient of the wave f
  double divergence = 0.0;     ///< the same for the corrected divergence of u = grad f (div u = lap f)
  double quadratic = 0.0;      ///< RMS |grad_sph q - grad q| (absolute), corrected gradient of a quadratic q
  double laplacian = 0.0;      ///< RMS |lap_sph f - c lap f| / RMS |lap f|, c from a quadratic on the same lattice
  double laplacian_raw = 0.0;  ///< RMS |lap_sph f - lap f| / RMS |lap f|
};

template <int Dim>
ConvergenceErrors measure_errors(int n_per_side, double perturbation, unsigned seed) {
  auto s = make_block<Dim>(1.0, 1.0 / n_per_side, true);
  if (perturbation > 0.0) perturb(s, perturbation, seed);
  const auto f = sample<Dim>(s, wave<Dim>);
  const auto u = sample_vector<Dim>(s, wave_gradient<Dim>);
  // q = x^T H x / 2 with a fixed H: its corrected gradient error is exactly the second-order Taylor term, the one
  // that sets the first-order convergence on a disordered lattice. (Not periodic, but every particle, ghost or
  // owned, carries q at its own position, so each support sees one smooth field.)
  Mat<Dim> hess = Mat<Dim>::Identity();
  hess(0, 1) = hess(1, 0) = -0.5;
  hess(Dim - 1, Dim - 1) = 3.0;
  const auto q = sample<Dim>(s, [&](const Vec<Dim>& x) { return 0.5 * x.dot(hess * x); });
  // The Laplacian's lattice factor c (see check_quadratic_laplacian), here as (1-8) applied to
  // |x - x_0|^2 / (2 Dim) on this lattice.
  const Vec<Dim> x0 = s.particles.position[0];
  const auto r2 = sample<Dim>(s, [&](const Vec<Dim>& x) { return (x - x0).squaredNorm() / (2.0 * Dim); });
  const double c = laplacian(s, r2, 0);
  double e_grad = 0, n_grad = 0, e_div = 0, e_quad = 0, e_lap = 0, e_raw = 0, n_lap = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const Vec<Dim>& x = s.particles.position[i];
    const Vec<Dim> g = wave_gradient<Dim>(x);
    const double lap = wave_laplacian<Dim>(x);
    e_grad += (gradient(s, f, i, true) - g).squaredNorm();
    n_grad += g.squaredNorm();
    e_div += std::pow(divergence(s, u, i, true) - lap, 2);
    e_quad += (gradient(s, q, i, true) - hess * x).squaredNorm();
    const double lap_sph = laplacian(s, f, i);
    e_lap += std::pow(lap_sph - c * lap, 2);
    e_raw += std::pow(lap_sph - lap, 2);
    n_lap += lap * lap;
  }
  const double n = static_cast<double>(s.n_owned());
  return {std::sqrt(e_grad / n_grad), std::sqrt(e_div / n_lap), std::sqrt(e_quad / n), std::sqrt(e_lap / n_lap),
          std::sqrt(e_raw / n_lap)};
}

double order(double coarse, double fine) { return std::log2(coarse / fine); }

template <int Dim>
void check_convergence_on_perturbed_lattice(int n0) {
  // 20% of dx in each component: clearly disordered, still no near-coincident pairs. A new random draw at each
  // resolution (fixed seeds, so the test is reproducible).
  const double perturbation = 0.2;
  ConvergenceErrors e[3];
  for (int level = 0; level < 3; ++level) e[level] = measure_errors<Dim>(n0 << level, perturbation, 100 + level);
  for (int level = 0; level < 3; ++level)
    std::printf(
        "dimension %d, perturbed lattice, dx = 1/%d: corrected gradient %.3e, corrected divergence %.3e, "
        "quadratic gradient %.3e\n",
        Dim, n0 << level, e[level].gradient, e[level].divergence, e[level].quadratic);
  double p_grad[2], p_div[2], p_quad[2];
  for (int k = 0; k < 2; ++k) {
    p_grad[k] = order(e[k].gradient, e[k + 1].gradient);
    p_div[k] = order(e[k].divergence, e[k + 1].divergence);
    p_quad[k] = order(e[k].quadratic, e[k + 1].quadratic);
  }
  std::printf(
      "dimension %d: observed orders: gradient %.2f %.2f, divergence %.2f %.2f, quadratic gradient %.2f "
      "%.2f\n",
      Dim, p_grad[0], p_grad[1], p_div[0], p_div[1], p_quad[0], p_quad[1]);
  // Expected order 1. The corrected operators are exact for linear fields (first-order consistent); the leading
  // error is the second-order Taylor term L_i sum_j V_j (r_ji^T H r_ji / 2) grad_i W_ij. On a regular lattice it
  // cancels by symmetry; on a disordered one it is O(h |H|) with a coefficient set by the (fixed, relative)
  // disorder. The quadratic q isolates exactly this term, so its observed order is 1 up to the randomness of the
  // lattices (measured 0.96-1.00): margin 0.15.
  for (double p : p_quad) CHECK(std::abs(p - 1.0) < 0.15);
  // For the wave the O(h) disorder term competes with the O(h^2) term that survives on a regular lattice and has
  // the larger coefficient at these resolutions (k h = 0.1-0.8), so the observed order lies between 1 and 2
  // (measured 1.36-1.87) and approaches 1 under refinement. Asserted: at least first order (margin 0.2 for the
  // random lattices) and no better than second order (+0.3).
  for (double p : p_grad) {
    CHECK(p > 0.8);
    CHECK(p < 2.3);
  }
  for (double p : p_div) {
    CHECK(p > 0.8);
    CHECK(p < 2.3);
  }
  // Accuracy, not only order: at the finest level errors are 0.6% (2D, dx = 1/80) and 1.5% (3D, dx = 1/48).
  CHECK(e[2].gradient < 0.03);
  CHECK(e[2].divergence < 0.03);
}

template <int Dim>
void check_laplacian_convergence_on_regular_lattice(int n0) {
  ConvergenceErrors e[3];
  for (int level = 0; level < 3; ++level) e[level] = measure_errors<Dim>(n0 << level, 0.0, 0);
  for (int level = 0; level < 3; ++level)
    std::printf(
        "dimension %d, regular lattice, dx = 1/%d: Laplacian (1-8) error %.3e after removing the lattice "
        "factor, %.3e before\n",
        Dim, n0 << level, e[level].laplacian, e[level].laplacian_raw);
  const double p[2] = {order(e[0].laplacian, e[1].laplacian), order(e[1].laplacian, e[2].laplacian)};
  std::printf("dimension %d: observed orders of the Laplacian %.2f %.2f\n", Dim, p[0], p[1]);
  // (1-8) is not consistent in the limit dx -> 0 at fixed h/dx: it returns c lap f with the lattice factor c of
  // the quadratic test (0.963 in 2D, 0.970 in 3D), plus truncation terms. On a regular lattice the odd terms
  // cancel by symmetry and the next even term (fourth derivatives times the fourth moment) is O(h^2): order 2
  // expected once c is removed. Margin 0.3 for the pre-asymptotic coarse level.
  for (double order_observed : p) CHECK(order_observed > 1.7);
  // Before removing c the relative error levels off at |1 - c| (3.7% in 2D, 3.0% in 3D; below 5% by the band of
  // the quadratic test) instead of vanishing.
  CHECK(e[2].laplacian_raw < 0.05);
  // (On a disordered lattice (1-8) does not converge at fixed h/dx: the first moment sum_j V_j F_ij r_ij no longer
  // vanishes and contributes O(disorder / h). With the 20% perturbation of the gradient test the relative error
  // was measured at 0.38, 0.82, 1.63 in 2D for dx = 1/20, 1/40, 1/80. A known property of the operator, not
  // asserted here.)
}

}  // namespace

TEST_CASE("corrected gradient and divergence converge at first order on a perturbed 2D lattice",
          "[operators][convergence]") {
  check_convergence_on_perturbed_lattice<2>(20);
}

TEST_CASE("corrected gradient and divergence converge at first order on a perturbed 3D lattice",
          "[operators][convergence]") {
  check_convergence_on_perturbed_lattice<3>(12);
}

TEST_CASE("Laplacian (1-8) converges at second order on a regular lattice up to its lattice factor",
          "[operators][convergence]") {
  check_laplacian_convergence_on_regular_lattice<2>(20);
  check_laplacian_convergence_on_regular_lattice<3>(12);
}
