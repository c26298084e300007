// Riemann-SPH (book section 1.3.3; Zhang, Hu & Adams 2017): the pair Riemann solver of
// src/operators/riemann_solver.hpp against the exact solution of the barotropic Riemann problem, and the scheme of
// solvers/riemann_scheme.hpp on an isolated patch of fluid: mass and momentum conserved to round-off, and energy lost
// only through the solver's dissipation.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "core/stage_log.hpp"
#include "fluid/equation_of_state.hpp"
#include "geometry/scene.hpp"
#include "operators/riemann_solver.hpp"
#include "operators/sph_operators.hpp"
#include "solvers/riemann_scheme.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::EquationOfState;
using isph::InterfaceState;
using isph::linearised_riemann;
using isph::RiemannLimiter;
using isph::RiemannState;
using isph::Vec;

constexpr double rho0 = 1000.0;
constexpr double c0 = 20.0;

RiemannLimiter full_dissipation() {
  RiemannLimiter l;
  l.type = RiemannLimiter::Type::none;
  return l;
}

RiemannState state(const EquationOfState& eos, double rho, double u) {
  return {rho, u, eos.pressure(rho), eos.local_sound_speed(rho)};
}

/// Velocity change across a wave of the barotropic Euler equations that takes density rho_k to rho (positive for a
/// compression): the integral of c/rho over a rarefaction, the Rankine-Hugoniot relation across a shock.
double wave_function(const EquationOfState& eos, double rho, double rho_k) {
  if (rho <= rho_k) {
    // Tait: c = c0 (rho/rho0)^3, so the integral of c/rho from rho_k to rho is c0 (rho^3 - rho_k^3) / (3 rho0^3).
    return c0 * (std::pow(rho / rho0, 3) - std::pow(rho_k / rho0, 3)) / 3.0;
  }
  const double dp = eos.pressure(rho) - eos.pressure(rho_k);
  return std::sqrt(dp * (rho - rho_k) / (rho * rho_k));
}

/// The exact interface state of the Riemann problem for the Tait fluid: the density rho* between the two waves solves
/// f(rho*, rho_L) + f(rho*, rho_R) = U_L - U_R (bisection to round-off); U* = U_L - f(rho*, rho_L), p* = p(rho*).
InterfaceState exact_riemann(const EquationOfState& eos, const RiemannState& l, const RiemannState& r) {
  double lo = 0.9 * std::min(l.rho, r.rho), hi = 1.1 * std::max(l.rho, r.rho);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    const double g = wave_function(eos, mid, l.rho) + wave_function(eos, mid, r.rho) - (l.u - r.u);
    (g > 0.0 ? hi : lo) = mid;
  }
  const double rho_star = 0.5 * (lo + hi);
  return {l.u - wave_function(eos, rho_star, l.rho), eos.pressure(rho_star)};
}

TEST_CASE("a contact (equal pressure and velocity) is an exact interface state", "[riemann]") {
  // Densities differ across a contact while pressure and normal velocity do not; the solver must return them
  // unchanged, with or without the limiter, to round-off (here: exactly, since the jumps are exactly zero).
  for (const RiemannLimiter& limiter : {RiemannLimiter(), full_dissipation()}) {
    const RiemannState l{1010.0, 0.37, 2500.0, 21.0}, r{995.0, 0.37, 2500.0, 19.0};
    const InterfaceState s = linearised_riemann(l, r, limiter);
    CHECK(s.u == 0.37);
    CHECK(s.p == 2500.0);
  }
}

TEST_CASE("small jumps give the acoustic states, within second order of the exact Riemann solution", "[riemann]") {
  // Linearising the barotropic Euler equations about the pair average is exact to first order in the jump eps, so the
  // linearised interface state must differ from the exact one by O(eps^2): relative to the jump, an error of O(eps)
  // whose coefficient is set by how fast the impedance rho c changes across the jump, (gamma + 1)/4 = 2 for Tait (a
  // first-order solver would leave a relative error of O(1)); and halving the jump must divide the error by about 4.
  // Checked for a compression (two shocks), an expansion (two rarefactions), a pressure jump at rest and a mix.
  const EquationOfState eos("tait", rho0, c0);
  struct Jump {
    double drho, du;  // per unit eps: density jump (relative to rho0) and velocity jump (relative to c0)
  };
  for (const Jump& jump : {Jump{0.0, 1.0}, Jump{0.0, -1.0}, Jump{1.0, 0.0}, Jump{0.7, -0.4}}) {
    double previous = 0.0;
    for (const double eps : {4e-3, 2e-3, 1e-3}) {
      const RiemannState l = state(eos, rho0 * (1.0 + 0.5 * eps * jump.drho), 0.5 * eps * jump.du * c0);
      const RiemannState r = state(eos, rho0 * (1.0 - 0.5 * eps * jump.drho), -0.5 * eps * jump.du * c0);
      const InterfaceState lin = linearised_riemann(l, r, full_dissipation());
      const InterfaceState ex = exact_riemann(eos, l, r);
      // Errors relative to the size of the jump: rho0 c0^2 eps in pressure, c0 eps in velocity.
      const double error = std::abs(lin.p - ex.p) / (rho0 * c0 * c0 * eps) + std::abs(lin.u - ex.u) / (c0 * eps);
      INFO("jump (" << jump.drho << ", " << jump.du << "), eps " << eps << ": relative error " << error);
      CHECK(error < 2.0 * eps);
      // Halving eps halves the relative error (the absolute error falls by 4): a ratio above 1.7.
      if (previous > 0.0) CHECK(previous / error > 1.7);
      previous = error;
    }
  }
}

TEST_CASE("the pair solver is symmetric under swapping i and j", "[riemann]") {
  // Seen from j the line reverses (e_ji = -e_ij): the left state is j's with velocity -u_j . e_ij. p* must be the same
  // and U* change sign, so that the interface velocity vector u* is one for the pair; with and without the limiter.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), rho(980.0, 1020.0), p(-500.0, 5000.0), c(18.0, 22.0);
  for (const RiemannLimiter& limiter : {RiemannLimiter(), full_dissipation()}) {
    for (int k = 0; k < 1000; ++k) {
      const RiemannState i{rho(rng), u(rng), p(rng), c(rng)}, j{rho(rng), u(rng), p(rng), c(rng)};
      const InterfaceState ij = linearised_riemann(i, j, limiter);
      const InterfaceState ji = linearised_riemann({j.rho, -j.u, j.p, j.c}, {i.rho, -i.u, i.p, i.c}, limiter);
      // Round-off: the sums are formed in the other order, a few ulps of the largest term.
      CHECK(ij.p == Approx(ji.p).epsilon(1e-14).margin(1e-10));
      CHECK(ij.u == Approx(-ji.u).epsilon(1e-14).margin(1e-13));
    }
  }
}

TEST_CASE("the low-dissipation limiter: none for a separating pair, full for a fast approach", "[riemann]") {
  // Zhang et al. (2017): beta = min(eta max(U_L - U_R, 0) / c, 1).
  const RiemannLimiter limiter;  // eta = 3
  const RiemannState l{1000.0, -0.5, 1000.0, 20.0}, r{1000.0, 0.5, 3000.0, 20.0};
  CHECK(linearised_riemann(l, r, limiter).p == 2000.0);  // separating: p* is the mean pressure
  const RiemannState fast_l{1000.0, 4.0, 1000.0, 20.0}, fast_r{1000.0, -4.0, 3000.0, 20.0};  // 8 > c / eta
  CHECK(linearised_riemann(fast_l, fast_r, limiter).p == linearised_riemann(fast_l, fast_r, full_dissipation()).p);
  const RiemannState slow_l{1000.0, 0.5, 1000.0, 20.0}, slow_r{1000.0, -0.5, 3000.0, 20.0};  // beta = 3 / 20
  CHECK(linearised_riemann(slow_l, slow_r, limiter).p == Approx(2000.0 + 0.5 * 0.15 * 1000.0 * 20.0 * 1.0));
  // The interface velocity keeps the full acoustic dissipation either way.
  CHECK(linearised_riemann(l, r, limiter).u == linearised_riemann(l, r, full_dissipation()).u);
}

// ---------------------------------------------------------------------------------------------------------------
// The scheme on an isolated patch: a square of fluid with no walls, no gravity and no viscosity, squeezed by an
// initial converging velocity field with a random part, so that it compresses, rebounds and rings.

struct Patch {
  isph::Case c;
  isph::ParticleSystem<2> s;
};

Patch make_patch(const std::string& limiter) {
  const std::string text = R"(
name: patch
dimension: 2
scheme: riemann
particle_spacing: 0.01
gravity: [0.0, 0.0]
fluid: {viscosity: 0.0}
time: {end: 1.0}
wcsph: {sound_speed: 20.0}
riemann: {limiter: )" + limiter +
                           R"(}
domain: {min: [-0.5, -0.5], max: [0.7, 0.7]}
geometry:
  - {type: fluid_box, min: [0.0, 0.0], max: [0.2, 0.2]}
)";
  isph::Case c = isph::read_case_text(text, "patch.yaml");
  isph::ParticleSystem<2> s(c, isph::build_scene<2>(c));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  auto& p = s.particles;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    p.velocity[i] = -10.0 * (p.position[i] - Vec<2>(0.1, 0.1)) + Vec<2>(noise(rng), noise(rng));
  s.update_neighbours(0);
  return {c, std::move(s)};
}

/// Kinetic plus internal energy, E = sum_i m_i (|u_i|^2 / 2 + e(rho_i)), with the internal energy of the Tait fluid
/// e(rho) = (B / rho0) [(rho/rho0)^(gamma-1) / (gamma-1) + rho0/rho - gamma/(gamma-1)], for which de/drho = p/rho^2
/// (book eqs. 1-19, 1-20 for a barotropic fluid: e depends on rho only).
double energy(const isph::ParticleSystem<2>& s, const EquationOfState& eos) {
  const double gamma = EquationOfState::tait_gamma;
  const double b = eos.sound_speed() * eos.sound_speed() * eos.reference_density() / gamma;
  double e = 0.0;
  const auto& p = s.particles;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const double r = p.density[i] / rho0;
    e += p.mass[i] * (0.5 * p.velocity[i].squaredNorm() +
                      b / rho0 * (std::pow(r, gamma - 1.0) / (gamma - 1.0) + 1.0 / r - gamma / (gamma - 1.0)));
  }
  return e;
}

/// The rate at which the pair dissipation removes energy, evaluated independently of the scheme from the pair solver:
/// with G = |grad_i W_ij| and the interface state's departures from the mean, dp = p* - p_bar and dU = U* - U_bar,
///   dE/dt = -sum over pairs 2 m_i m_j / (rho_i rho_j) G [dp (U_L - U_R) + dU (p_L - p_R)]   (docs/theory.md)
/// (each term >= 0: dp has the sign of U_L - U_R, dU of p_L - p_R). The neighbour list holds every pair twice.
double dissipation_rate(const isph::ParticleSystem<2>& s, const EquationOfState& eos, const RiemannLimiter& limiter) {
  double d = 0.0;
  const auto& p = s.particles;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const isph::PairGeometry<2> pair(s.kernel, p.position[i], p.position[j]);
      if (!(pair.r > 0.0)) continue;
      const Vec<2> e = -pair.r_ij / pair.r;
      const RiemannState l{p.density[i], p.velocity[i].dot(e), p.pressure[i], eos.local_sound_speed(p.density[i])};
      const RiemannState r{p.density[j], p.velocity[j].dot(e), p.pressure[j], eos.local_sound_speed(p.density[j])};
      const InterfaceState star = linearised_riemann(l, r, limiter);
      const double dp = star.p - 0.5 * (l.p + r.p), du = star.u - 0.5 * (l.u + r.u);
      d += 0.5 * 2.0 * p.mass[i] * p.mass[j] / (p.density[i] * p.density[j]) * pair.grad.norm() *
           (dp * (l.u - r.u) + du * (l.p - r.p));
    }
  }
  return d;
}

struct History {
  double mass0, mass1;
  Vec<2> momentum0, momentum1;
  double momentum_scale;  ///< sum m |u| at the start
  double energy0, energy1, dissipated;
};

History run_patch(const std::string& limiter_name, double dt, int steps) {
  Patch patch = make_patch(limiter_name);
  auto& s = patch.s;
  isph::StageLog log;
  isph::RiemannScheme<2> scheme(patch.c, s, log);
  scheme.start();
  const EquationOfState& eos = scheme.equation_of_state();
  RiemannLimiter limiter;
  if (limiter_name == "none") limiter.type = RiemannLimiter::Type::none;
  const auto totals = [&](double& mass, Vec<2>& momentum, double& scale) {
    mass = 0.0, scale = 0.0;
    momentum.setZero();
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      mass += s.particles.mass[i];
      momentum += s.particles.mass[i] * s.particles.velocity[i];
      scale += s.particles.mass[i] * s.particles.velocity[i].norm();
    }
  };
  History h{};
  totals(h.mass0, h.momentum0, h.momentum_scale);
  // The fluid starts at rho0 (no gravity: start() leaves it), so p = 0 and the state is consistent.
  for (std::size_t i = 0; i < s.n_owned(); ++i) s.particles.pressure[i] = eos.pressure(s.particles.density[i]);
  h.energy0 = energy(s, eos);
  double rate = dissipation_rate(s, eos, limiter), t = 0.0;
  for (int n = 0; n < steps; ++n) {
    scheme.step(t, dt, n + 1);  // ends with the fluid pressure of the new density
    t += dt;
    s.update_neighbours(n + 1);
    const double next = dissipation_rate(s, eos, limiter);
    h.dissipated += 0.5 * dt * (rate + next);  // trapezoidal rule, second order like the scheme
    rate = next;
  }
  double scale = 0.0;
  totals(h.mass1, h.momentum1, scale);
  h.energy1 = energy(s, eos);
  return h;
}

TEST_CASE("isolated patch: mass and momentum conserved to round-off", "[riemann]") {
  for (const char* limiter : {"low_dissipation", "none"}) {
    const History h = run_patch(limiter, 1e-4, 200);
    INFO("limiter " << limiter);
    // Mass: particles carry fixed masses and none is created or lost (book eq. 1-17 changes density, not mass).
    CHECK(h.mass1 == h.mass0);
    // Momentum: every pair force -2 m_i m_j p* / (rho_i rho_j) grad_i W_ij is antisymmetric (p* is symmetric, grad
    // W antisymmetric) and there is no external force, so sum m u changes only by round-off: 400 particles x 20
    // neighbours x 400 rate evaluations, each a few ulps (1e-16) of the momentum scale sum m |u|: below 1e-12.
    CHECK((h.momentum1 - h.momentum0).norm() < 1e-12 * h.momentum_scale);
  }
}

TEST_CASE("isolated patch: energy decays only through the stated dissipation", "[riemann][convergence]") {
  // The semi-discrete scheme satisfies dE/dt = -D exactly (D from the pair solver, dissipation_rate above); the
  // predictor-corrector and the trapezoidal sum of D are second order, so the balance residual
  // E(T) - E(0) + integral of D must fall by about 4 when dt halves, and be small against the energy dissipated.
  for (const char* limiter : {"low_dissipation", "none"}) {
    double previous = 0.0;
    for (const int refinement : {1, 2, 4}) {
      const History h = run_patch(limiter, 1e-4 / refinement, 100 * refinement);  // to t = 0.01 s
      const double residual = h.energy1 - h.energy0 + h.dissipated;
      INFO("limiter " << limiter << ", dt = " << 1e-4 / refinement << ": E0 " << h.energy0 << ", E1 " << h.energy1
                      << ", dissipated " << h.dissipated << ", residual " << residual);
      CHECK(h.dissipated > 0.0);
      CHECK(h.energy1 < h.energy0);
      // dt = 1e-4 s is an acoustic CFL c0 dt / h of 0.15; the residual is then 0.15% (low_dissipation) and 0.03%
      // (none) of the energy dissipated, and it falls as dt^2 (measured ratios 3.4 to 3.8 per halving). The bound
      // 1% leaves room for a change of the test's setup but not for a dissipation the formula does not state, which
      // would not shrink with dt.
      CHECK(std::abs(residual) < 0.01 * h.dissipated);
      if (previous > 0.0) CHECK(previous / std::abs(residual) > 3.0);
      previous = std::abs(residual);
    }
  }
}

}  // namespace
