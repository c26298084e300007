#include "solvers/isph_scheme.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "collision/particle_collision.hpp"
#include "core/error.hpp"
#include "operators/sph_operators.hpp"
#include "operators/viscous_term.hpp"
#include "shifting/particle_shifting.hpp"
#include "solvers/time_step.hpp"

namespace isph {

template <int Dim>
IsphScheme<Dim>::IsphScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log)
    : case_(c),
      s_(system),
      log_(log),
      stages_{log.add("free_surface", "isphFreeSurface"),
              log.add("predict", "isphPredict"),
              log.add("assemble", "isphAssemblePPE"),
              log.add("solve", "isphSolvePPE"),
              log.add("correct", "isphCorrect"),
              log.add("advance", "isphAdvance"),
              log.add("shift", "isphShift")},
      solver_(system.comm.comm(), c.pressure_solver) {}

template <int Dim>
double IsphScheme<Dim>::time_step() const {
  return incompressible_time_step(s_, case_.time);
}

template <int Dim>
StepReport IsphScheme<Dim>::step(double t, double dt, std::int64_t step_index) {
  StepReport report;
  report.n_surface = log_.time(stages_.free_surface, [&] { return detect_free_surface(); });
  log_.time(stages_.predict, [&] { predict(t, dt); });
  log_.time(stages_.assemble, [&] { assemble_ppe(dt); });
  const PpeSolveResult solved = log_.time(stages_.solve, [&] { return solve_ppe(step_index); });
  log_.time(stages_.correct, [&] { correct(dt); });
  log_.time(stages_.advance, [&] { advance(t, dt); });
  if (case_.shifting.enabled) log_.time(stages_.shift, [&] { shift(dt); });
  report.ksp_iterations = solved.iterations;
  report.ksp_residual = solved.residual;
  return report;
}

template <int Dim>
std::int64_t IsphScheme<Dim>::detect_free_surface() {
  return isph::detect_free_surface(s_, case_.free_surface, surface_);
}

template <int Dim>
void IsphScheme<Dim>::predict(double t, double dt) {
  auto& p = s_.particles;
  const auto n = static_cast<std::int64_t>(s_.n_owned());
  wall_motion(s_, t, motion_);
  extrapolate_wall_velocity(s_, motion_, u_visc_);
  u_star_.resize(p.size());
  const double eta2 = laplacian_eta2(s_.kernel.h());
  const Vec<Dim> force = s_.gravity + s_.body_force;

#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (is_wall(p.kind[i])) {
      // The wall's "intermediate velocity": what a fluid particle moving with the wall would have after the
      // predictor. With it, fluid resting on a wall has div(u*) = 0 and the projection leaves it at rest, while
      // fluid moving into the wall sees compression.
      u_star_[i] = motion_.velocity[i] + dt * s_.gravity;
      continue;
    }
    Vec<Dim> viscous = Vec<Dim>::Zero();
    if (s_.nu > 0.0) {
      for (auto k = s_.neighbours().begin(i); k < s_.neighbours().end(i); ++k) {
        const std::int32_t j = s_.neighbours().index[k];
        const PairGeometry<Dim> pair(s_.kernel, p.position[i], p.position[j]);
        viscous += viscous_term_pair(pair, s_.nu, s_.volume(j), eta2, u_visc_[i], u_visc_[j]);
      }
    }
    u_star_[i] = p.velocity[i] + dt * (viscous + force);
  }
  s_.halo().update(u_star_, s_.n_owned());
  compute_wall_gradient();
}

template <int Dim>
void IsphScheme<Dim>::compute_wall_gradient() {
  const auto& p = s_.particles;
  const auto n = static_cast<std::int64_t>(s_.n_owned());
  wall_gradient_.assign(n, s_.rho0 * s_.gravity);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    double weight = 0.0;
    Vec<Dim> acceleration = Vec<Dim>::Zero();
    for (auto k = s_.neighbours().begin(i); k < s_.neighbours().end(i); ++k) {
      const std::int32_t j = s_.neighbours().index[k];
      if (!is_wall(p.kind[j])) continue;
      const double w = s_.kernel.value((p.position[i] - p.position[j]).norm());
      weight += w;
      acceleration += w * motion_.acceleration[j];
    }
    if (weight > 0.0) wall_gradient_[i] = s_.rho0 * (s_.gravity - acceleration / weight);
  }
}

template <int Dim>
void IsphScheme<Dim>::assemble_ppe(double dt) {
  number_ppe_rows(s_, ppe_);
  isph::assemble_ppe(s_, u_star_, wall_gradient_, dt, ppe_);
}

template <int Dim>
PpeSolveResult IsphScheme<Dim>::solve_ppe(std::int64_t step_index) {
  auto& p = s_.particles;
  p_rows_.resize(ppe_.n_local);
  for (PetscInt r = 0; r < ppe_.n_local; ++r) p_rows_[r] = p.pressure[ppe_.particle[r]];
  const PpeSolveResult result = solver_.solve(ppe_, p_rows_);
  for (PetscInt r = 0; r < ppe_.n_local; ++r) p.pressure[ppe_.particle[r]] = p_rows_[r];
  s_.halo().update(p.pressure, s_.n_owned());
  // The diverged pressure stays in the particles: the diagnostic frame written on failure shows it.
  if (result.reason < 0) {
    std::ostringstream msg;
    msg << "step " << step_index << ": the pressure Poisson solve did not converge: KSP reason "
        << converged_reason_name(result.reason) << " after " << result.iterations << " iterations (residual norm "
        << result.residual << "); try -ppe_ksp_monitor to watch it, or a smaller time.cfl";
    throw RunError(msg.str());
  }
  return result;
}

template <int Dim>
void IsphScheme<Dim>::correct(double dt) {
  auto& p = s_.particles;
  const auto n = static_cast<std::int64_t>(s_.n_owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (is_wall(p.kind[i])) continue;
    // grad p, difference form with the kernel-gradient correction; a wall neighbour carries the Neumann ghost
    // pressure p_i + Gw_i . (r_j - r_i), the same the PPE used.
    Vec<Dim> sum = Vec<Dim>::Zero();
    const Vec<Dim> xi = p.position[i];
    for (auto k = s_.neighbours().begin(i); k < s_.neighbours().end(i); ++k) {
      const std::int32_t j = s_.neighbours().index[k];
      const PairGeometry<Dim> pair(s_.kernel, xi, p.position[j]);
      const double dp = is_wall(p.kind[j]) ? wall_gradient_[i].dot(p.position[j] - xi) : p.pressure[j] - p.pressure[i];
      sum += s_.volume(j) * dp * pair.grad;
    }
    p.velocity[i] = u_star_[i] - (dt / s_.rho0) * (surface_.correction[i] * sum);
  }
}

template <int Dim>
void IsphScheme<Dim>::advance(double t, double dt) {
  auto& p = s_.particles;
  const auto n = static_cast<std::int64_t>(s_.n_owned());
  if (case_.collision.enabled) resolve_collisions(s_, motion_, case_.collision);
  // Walls go exactly where their prescribed motion puts them at t + dt.
  WallMotion<Dim> next;
  wall_motion(s_, t + dt, next, /*move=*/true);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (is_wall(p.kind[i])) continue;
    // Symplectic Euler: the pressure force was evaluated at r^n, so moving with u^{n+1} keeps the discrete energy
    // of an oscillation bounded; the average (u^n + u^{n+1})/2 would amplify every surface wave by a factor
    // 1 + (omega dt)^2 / 4 per step (docs/theory.md).
    p.position[i] += dt * p.velocity[i];
  }
}

template <int Dim>
void IsphScheme<Dim>::shift(double dt) {
  // The neighbour list is from r^n; particles moved at most C_u h since, so pairs that entered the support are at
  // its edge where W and grad W are negligible.
  shift_particles(s_, surface_.normal, dt, case_.shifting);
}

template <int Dim>
void IsphScheme<Dim>::prepare_output(double t) {
  // Wall pressures (for output, probes and forces) by Adami's extrapolation from the fluid, and surface flags,
  // for the present positions.
  wall_motion(s_, t, motion_);
  isph::detect_free_surface(s_, case_.free_surface, surface_);
  extrapolate_wall_pressure(s_, motion_);
  // A frame is a possible restart point: the next solve builds a fresh preconditioner, as a restart from this
  // frame would (PressureSolver).
  solver_.invalidate_preconditioner();
}

template class IsphScheme<2>;
template class IsphScheme<3>;

}  // namespace isph
