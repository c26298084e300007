#include "solvers/wcsph_scheme.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "operators/lattice_sums.hpp"
#include "operators/sph_operators.hpp"
#include "operators/viscous_term.hpp"
#include "solvers/time_step.hpp"

namespace isph {

template <int Dim>
WcsphScheme<Dim>::WcsphScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log)
    : case_(c),
      s_(system),
      log_(log),
      stages_{log.add("equation_of_state", "isphEOS"), log.add("rates", "isphRates"),
              log.add("half_step", "isphHalfStep"), log.add("full_step", "isphFullStep")},
      eos_(c.wcsph.equation_of_state, system.rho0,
           weakly_compressible_sound_speed(c.wcsph.sound_speed, c.wcsph.expected_max_speed, system.gravity.norm(),
                                           system.fluid_height, system.dx)) {}

template <int Dim>
void WcsphScheme<Dim>::start() {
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
std::string WcsphScheme<Dim>::solver_description() const {
  std::ostringstream d;
  d << "explicit (c0 = " << eos_.sound_speed() << " m/s, " << eos_.name() << " EOS)";
  return d.str();
}

template <int Dim>
double WcsphScheme<Dim>::time_step() const {
  const double h = s_.kernel.h();
  const double u = max_fluid_speed(s_);
  return std::min(incompressible_time_step(s_, case_.time), case_.wcsph.acoustic_cfl * h / (eos_.sound_speed() + u));
}

template <int Dim>
void WcsphScheme<Dim>::update_fluid_pressure() {
  auto& p = s_.particles;
  for (std::size_t i = 0; i < s_.n_owned(); ++i)
    if (is_fluid(p.kind[i])) p.pressure[i] = eos_.pressure(p.density[i]);
}

template <int Dim>
void WcsphScheme<Dim>::update_pressure(double t) {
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
void WcsphScheme<Dim>::rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du) {
  auto& p = s_.particles;
  const auto n = static_cast<std::int64_t>(s_.n_owned());
  const double h = s_.kernel.h();
  const double eta2 = laplacian_eta2(h);
  const double alpha = case_.wcsph.artificial_viscosity;
  const double delta = case_.wcsph.density_diffusion ? case_.wcsph.density_diffusion_coefficient : 0.0;
  // The Morris term divided by the Laplacian's lattice factor, as in the ISPH predictor (exact on the lattice).
  const double nu = case_.wcsph.laminar_viscosity ? s_.nu / lattice_laplacian_factor(s_.kernel, s_.dx) : 0.0;
  const double c0 = eos_.sound_speed();
  const Vec<Dim> force = s_.gravity + s_.body_force;
  extrapolate_wall_velocity(s_, motion_, u_visc_);
  drho.assign(n, 0.0);
  du.assign(n, Vec<Dim>::Zero());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double rho_i = p.density[i], p_i = p.pressure[i];
    double d_rho = 0.0;
    Vec<Dim> acc = Vec<Dim>::Zero();
    for (auto k = s_.neighbours().begin(i); k < s_.neighbours().end(i); ++k) {
      const std::int32_t j = s_.neighbours().index[k];
      const PairGeometry<Dim> pair(s_.kernel, p.position[i], p.position[j]);
      const double rho_j = p.density[j], m_j = p.mass[j];
      const bool wall = is_wall(p.kind[j]);
      // Continuity (1-17): walls move with their prescribed velocity.
      const Vec<Dim> u_j = wall ? motion_.velocity[j] : p.velocity[j];
      const Vec<Dim> u_ij = p.velocity[i] - u_j;
      d_rho += m_j * u_ij.dot(pair.grad);
      if (delta > 0.0 && !wall && pair.r > 0.0) {
        // Diffuse only the dynamic part of the density difference: its hydrostatic part rho_H(p_j - p_i) with
        // p_j - p_i = rho0 g . (r_j - r_i) is removed (Fourtakas et al. 2019), or still water would diffuse its
        // hydrostatic stratification away and ring.
        const double rho_h = eos_.density(p_i + s_.rho0 * s_.gravity.dot(-pair.r_ij)) - eos_.density(p_i);
        d_rho += delta * h * c0 * (m_j / rho_j) * 2.0 * (rho_j - rho_i - rho_h) * (-pair.r_ij).dot(pair.grad) /
                 (pair.r * pair.r);
      }
      // Momentum (1-15) with Monaghan's artificial viscosity (1-18).
      double coeff = p_i / (rho_i * rho_i) + p.pressure[j] / (rho_j * rho_j);
      const double ur = u_ij.dot(pair.r_ij);
      if (alpha > 0.0 && ur < 0.0) {
        const double mu = h * ur / (pair.r * pair.r + eta2);
        coeff += -alpha * c0 * mu / (0.5 * (rho_i + rho_j));
      }
      acc -= m_j * coeff * pair.grad;
      if (nu > 0.0) acc += (2.0 * nu * (m_j / rho_j) * pair.laplacian_factor(eta2)) * (u_visc_[i] - u_visc_[j]);
    }
    drho[i] = d_rho;
    du[i] = acc + force;
  }
}

template <int Dim>
StepReport WcsphScheme<Dim>::step(double t, double dt, std::int64_t /*step_index*/) {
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
void WcsphScheme<Dim>::half_step(double t, double dt) {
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
void WcsphScheme<Dim>::full_step(double t, double dt) {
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
void WcsphScheme<Dim>::prepare_output(double t) {
  update_pressure(t);
  isph::detect_free_surface(s_, case_.free_surface, surface_);
}

template class WcsphScheme<2>;
template class WcsphScheme<3>;

}  // namespace isph
