#include "solvers/weakly_compressible_scheme.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "solvers/time_step.hpp"

namespace isph {

namespace {

/// The largest speed a case sets directly: initial fluid velocities, wall velocities at t = 0 (a Couette plate), and
/// the maximum speed |f| H^2 / (8 nu) of a plane Poiseuille flow driven by the body force f across the fluid's height
/// H. Used for c0 only when there is no gravity to set it (weakly_compressible_sound_speed).
template <int Dim>
double imposed_speed(ParticleSystem<Dim>& s) {
  WallMotion<Dim> start;
  wall_motion(s, 0.0, start);
  double u = s.nu > 0.0 ? s.body_force.norm() * s.fluid_height * s.fluid_height / (8.0 * s.nu) : 0.0;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    u = std::max(u, is_wall(s.particles.kind[i]) ? start.velocity[i].norm() : s.particles.velocity[i].norm());
  return s.comm.max(u);
}

}  // namespace

template <int Dim>
WeaklyCompressibleScheme<Dim>::WeaklyCompressibleScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log)
    : case_(c),
      s_(system),
      eos_(c.wcsph.equation_of_state, system.rho0,
           weakly_compressible_sound_speed(c.wcsph.sound_speed, c.wcsph.expected_max_speed, system.gravity.norm(),
                                           system.fluid_height, system.dx, imposed_speed(system))),
      log_(log),
      stages_{log.add("equation_of_state", "isphEOS"), log.add("rates", "isphRates"),
              log.add("half_step", "isphHalfStep"), log.add("full_step", "isphFullStep")} {}

template <int Dim>
void WeaklyCompressibleScheme<Dim>::start() {
  // The equation of state (1-1) gives pressure from density, so fluid generated at rho0 starts at p = 0: still
  // water would fall under gravity and ring acoustically for many periods 4 H / c0 before viscosity settles it.
  // Starting from the hydrostatic density rho(p) with p = rho0 |g| (top - y) puts it at equilibrium instead.
  // `top` is the highest fluid particle in the particle's column (width dx) plus dx/2, so several bodies of water
  // (a dam-break column and a wet bed beside it) each get their own depth. O(N) with a hash map of columns.
  auto& p = s_.particles;
  const int up = Dim - 1;
  const double g = -s_.gravity[up];
  if (!(g > 0.0)) return;  // no downward gravity: no hydrostatic pressure
  const auto column = [&](std::size_t i) {
    std::int64_t key = 0;
    for (int d = 0; d < Dim - 1; ++d)
      key = key * 1000003 + static_cast<std::int64_t>(std::floor(p.position[i][d] / s_.dx));
    return key;
  };
  std::unordered_map<std::int64_t, double> top;
  for (std::size_t i = 0; i < s_.n_owned(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    auto [it, inserted] = top.emplace(column(i), p.position[i][up]);
    if (!inserted) it->second = std::max(it->second, p.position[i][up]);
  }
  if (s_.comm.size() > 1) {
    // A column can span several ranks: its top is the highest over all of them.
    struct ColumnTop {
      std::int64_t key;
      double height;
    };
    std::vector<ColumnTop> local;
    for (const auto& [key, height] : top) local.push_back({key, height});
    for (const ColumnTop& c : s_.comm.all_gather(local)) {
      auto [it, inserted] = top.emplace(c.key, c.height);
      if (!inserted) it->second = std::max(it->second, c.height);
    }
  }
  for (std::size_t i = 0; i < s_.n_owned(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double depth = top[column(i)] + 0.5 * s_.dx - p.position[i][up];
    p.density[i] = eos_.density(s_.rho0 * g * depth);
    p.pressure[i] = eos_.pressure(p.density[i]);
  }
  s_.halo().update(p.density, s_.n_owned());
}

template <int Dim>
std::string WeaklyCompressibleScheme<Dim>::solver_description() const {
  std::ostringstream d;
  d << "explicit (c0 = " << eos_.sound_speed() << " m/s, " << eos_.name() << " EOS)";
  return d.str();
}

template <int Dim>
double WeaklyCompressibleScheme<Dim>::time_step() const {
  const double h = s_.kernel.h();
  const double u = max_fluid_speed(s_);
  return std::min(incompressible_time_step(s_, case_.time), case_.wcsph.acoustic_cfl * h / (eos_.sound_speed() + u));
}

template <int Dim>
void WeaklyCompressibleScheme<Dim>::update_fluid_pressure() {
  auto& p = s_.particles;
  for (std::size_t i = 0; i < s_.n_owned(); ++i)
    if (is_fluid(p.kind[i])) p.pressure[i] = eos_.pressure(p.density[i]);
}

template <int Dim>
void WeaklyCompressibleScheme<Dim>::update_pressure(double t) {
  auto& p = s_.particles;
  update_fluid_pressure();
  s_.halo().update(p.pressure, s_.n_owned());
  // Adami et al. (2012): wall pressure from the fluid, wall density from the equation of state.
  wall_motion(s_, t, motion_);
  extrapolate_wall_pressure(s_, motion_);
  for (std::size_t i = 0; i < s_.n_owned(); ++i)
    if (is_wall(p.kind[i])) p.density[i] = eos_.density(p.pressure[i]);
  s_.halo().update(p.density, s_.n_owned());
}

template <int Dim>
StepReport WeaklyCompressibleScheme<Dim>::step(double t, double dt, std::int64_t /*step_index*/) {
  // Predictor-corrector (Monaghan 1994): half step with the rates at t^n, rates at the midpoint, full step.
  log_.time(stages_.equation_of_state, [&] { update_pressure(t); });
  log_.time(stages_.rates, [&] { rates(drho_, du_); });
  log_.time(stages_.half_step, [&] { half_step(t, dt); });
  log_.time(stages_.equation_of_state, [&] { update_pressure(t + 0.5 * dt); });
  log_.time(stages_.rates, [&] { rates(drho_, du_); });
  log_.time(stages_.full_step, [&] { full_step(t, dt); });
  log_.time(stages_.equation_of_state, [&] { update_fluid_pressure(); });
  return StepReport{};
}

template <int Dim>
void WeaklyCompressibleScheme<Dim>::half_step(double t, double dt) {
  auto& p = s_.particles;
  const auto n = s_.n_owned();
  rho0_state_.assign(p.density.begin(), p.density.begin() + n);
  u0_state_.assign(p.velocity.begin(), p.velocity.begin() + n);
  x0_state_.assign(p.position.begin(), p.position.begin() + n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.density[i] += 0.5 * dt * drho_[i];
    p.velocity[i] += 0.5 * dt * du_[i];
    p.position[i] += 0.5 * dt * p.velocity[i];
  }
  WallMotion<Dim> half;
  wall_motion(s_, t + 0.5 * dt, half, /*move=*/true);
  s_.halo().update(p.density, n);
  s_.halo().update(p.velocity, n);
  // The midpoint rates are evaluated at the midpoint positions, of ghosts too.
  s_.halo().update_positions(p.position, n);
}

template <int Dim>
void WeaklyCompressibleScheme<Dim>::full_step(double t, double dt) {
  auto& p = s_.particles;
  const auto n = s_.n_owned();
  WallMotion<Dim> end;
  wall_motion(s_, t + dt, end, /*move=*/true);
  for (std::size_t i = 0; i < n; ++i) {
    if (is_wall(p.kind[i])) continue;
    p.density[i] = rho0_state_[i] + dt * drho_[i];
    p.velocity[i] = u0_state_[i] + dt * du_[i];
    p.position[i] = x0_state_[i] + 0.5 * dt * (u0_state_[i] + p.velocity[i]);
  }
}

template <int Dim>
void WeaklyCompressibleScheme<Dim>::prepare_output(double t) {
  update_pressure(t);
  isph::detect_free_surface(s_, case_.free_surface, surface_);
}

template class WeaklyCompressibleScheme<2>;
template class WeaklyCompressibleScheme<3>;

}  // namespace isph
