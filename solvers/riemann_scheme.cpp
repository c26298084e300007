#include "solvers/riemann_scheme.hpp"

#include <sstream>

#include "operators/lattice_sums.hpp"
#include "operators/sph_operators.hpp"
#include "operators/viscous_term.hpp"

namespace isph {

template <int Dim>
RiemannScheme<Dim>::RiemannScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log)
    : WeaklyCompressibleScheme<Dim>(c, system, log), reconstruct_(c.riemann.hydrostatic_reconstruction) {
  limiter_.type = c.riemann.limiter == "none" ? RiemannLimiter::Type::none : RiemannLimiter::Type::low_dissipation;
  limiter_.coefficient = c.riemann.limiter_coefficient;
}

template <int Dim>
std::string RiemannScheme<Dim>::solver_description() const {
  std::ostringstream d;
  d << WeaklyCompressibleScheme<Dim>::solver_description() << ", linearised Riemann solver with ";
  if (limiter_.type == RiemannLimiter::Type::none) {
    d << "full dissipation";
  } else {
    d << "low-dissipation limiter eta = " << limiter_.coefficient;
  }
  return d.str();
}

template <int Dim>
void RiemannScheme<Dim>::wall_normals() {
  const auto& s = this->s_;
  const auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  normal_.assign(n, Vec<Dim>::Zero());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    Vec<Dim> sum = Vec<Dim>::Zero();
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      if (!is_wall(p.kind[j])) continue;
      const PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      sum += s.volume(j) * pair.grad;  // grad_i W_ij points from i towards j
    }
    const double norm = sum.norm();
    if (norm > 0.0) normal_[i] = sum / norm;
  }
}

template <int Dim>
void RiemannScheme<Dim>::rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du) {
  auto& s = this->s_;
  const auto& eos = this->eos_;
  const auto& motion = this->motion_;
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  const double eta2 = laplacian_eta2(s.kernel.h());
  // The Morris term divided by the Laplacian's lattice factor, as in the ISPH predictor (exact on the lattice).
  const double nu = this->case_.wcsph.laminar_viscosity ? s.nu / lattice_laplacian_factor(s.kernel, s.dx) : 0.0;
  const Vec<Dim> force = s.gravity + s.body_force;
  // No-slip wall velocity for the viscous term; wall normals for the wall's state in the Riemann problem.
  extrapolate_wall_velocity(s, motion, u_visc_);
  wall_normals();
  sound_.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) sound_[k] = eos.local_sound_speed(p.density[k]);
  drho.assign(n, 0.0);
  du.assign(n, Vec<Dim>::Zero());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double rho_i = p.density[i];
    const Vec<Dim>& u_i = p.velocity[i];
    double d_rho = 0.0;
    Vec<Dim> acc = Vec<Dim>::Zero();
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      if (!(pair.r > 0.0)) continue;  // coincident particles: no direction, and grad W = 0
      const bool wall = is_wall(p.kind[j]);
      const double rho_j = p.density[j], v_j = p.mass[j] / rho_j;
      const Vec<Dim> e = -pair.r_ij / pair.r;  // from i to j
      // A wall carries i's velocity reflected in the wall's frame across the wall normal: impermeable, free slip.
      const Vec<Dim> u_j =
          wall ? Vec<Dim>(u_i - 2.0 * (u_i - motion.velocity[j]).dot(normal_[i]) * normal_[i]) : p.velocity[j];
      // Hydrostatic reconstruction to the midpoint: p_L - p_R loses rho_bar g_eff . r_ij, p_bar is unchanged.
      double jump = 0.0;
      if (reconstruct_) {
        const Vec<Dim> g_eff = wall ? Vec<Dim>(s.gravity - motion.acceleration[j]) : s.gravity;
        jump = 0.5 * (rho_i + rho_j) * g_eff.dot(pair.r_ij);
      }
      const RiemannState left{rho_i, u_i.dot(e), p.pressure[i] - 0.5 * jump, sound_[i]};
      const RiemannState right{rho_j, u_j.dot(e), p.pressure[j] + 0.5 * jump, sound_[j]};
      const InterfaceState star = linearised_riemann(left, right, limiter_);
      // u* = U* e + the mean tangential velocity; only its part along grad W (parallel to e) enters.
      const Vec<Dim> u_bar = 0.5 * (u_i + u_j);
      const Vec<Dim> u_star = u_bar + (star.u - u_bar.dot(e)) * e;
      d_rho += 2.0 * rho_i * v_j * (u_i - u_star).dot(pair.grad);
      acc -= (2.0 * p.mass[j] * star.p / (rho_i * rho_j)) * pair.grad;
      if (nu > 0.0) acc += viscous_term_pair(pair, nu, v_j, eta2, u_visc_[i], u_visc_[j]);
    }
    drho[i] = d_rho;
    du[i] = acc + force;
  }
}

template class RiemannScheme<2>;
template class RiemannScheme<3>;

}  // namespace isph
