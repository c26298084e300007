#include "solvers/wcsph_scheme.hpp"

#include "operators/lattice_sums.hpp"
#include "operators/sph_operators.hpp"
#include "operators/viscous_term.hpp"

namespace isph {

template <int Dim>
void WcsphScheme<Dim>::rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du) {
  auto& s = this->s_;
  const auto& c = this->case_;
  const auto& eos = this->eos_;
  const auto& motion = this->motion_;
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  const double h = s.kernel.h();
  const double eta2 = laplacian_eta2(h);
  const double alpha = c.wcsph.artificial_viscosity;
  const double delta = c.wcsph.density_diffusion ? c.wcsph.density_diffusion_coefficient : 0.0;
  // The Morris term divided by the Laplacian's lattice factor, as in the ISPH predictor (exact on the lattice).
  const double nu = c.wcsph.laminar_viscosity ? s.nu / lattice_laplacian_factor(s.kernel, s.dx) : 0.0;
  const double c0 = eos.sound_speed();
  const Vec<Dim> force = s.gravity + s.body_force;
  extrapolate_wall_velocity(s, motion, u_visc_);
  drho.assign(n, 0.0);
  du.assign(n, Vec<Dim>::Zero());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double rho_i = p.density[i], p_i = p.pressure[i];
    double d_rho = 0.0;
    Vec<Dim> acc = Vec<Dim>::Zero();
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      const double rho_j = p.density[j], m_j = p.mass[j];
      const bool wall = is_wall(p.kind[j]);
      // Continuity (1-17): walls move with their prescribed velocity.
      const Vec<Dim> u_j = wall ? motion.velocity[j] : p.velocity[j];
      const Vec<Dim> u_ij = p.velocity[i] - u_j;
      d_rho += m_j * u_ij.dot(pair.grad);
      if (delta > 0.0 && !wall && pair.r > 0.0) {
        // Diffuse only the dynamic part of the density difference: its hydrostatic part rho_H(p_j - p_i) with
        // p_j - p_i = rho0 g . (r_j - r_i) is removed (Fourtakas et al. 2019), or still water would diffuse its
        // hydrostatic stratification away and ring.
        const double rho_h = eos.density(p_i + s.rho0 * s.gravity.dot(-pair.r_ij)) - eos.density(p_i);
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
      if (nu > 0.0) acc += viscous_term_pair(pair, nu, m_j / rho_j, eta2, u_visc_[i], u_visc_[j]);
    }
    drho[i] = d_rho;
    du[i] = acc + force;
  }
}

template class WcsphScheme<2>;
template class WcsphScheme<3>;

}  // namespace isph
