#pragma once
// Weakly compressible SPH with delta-SPH (book section 1.3.1), the first comparison scheme. The equation of state,
// hydrostatic start, Adami walls and the predictor-corrector are those of every weakly compressible scheme
// (solvers/weakly_compressible_scheme.hpp); what is WCSPH's own are the pair interactions of rates():
//
//   continuity (1-17):  D rho_i/Dt = sum_j m_j (u_i - u_j) . grad_i W_ij + delta-SPH diffusion
//   momentum (1-15):    D u_i/Dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + nu lap(u) + g + f
//   artificial viscosity (1-18), Monaghan:  Pi_ij = -alpha h c0 mu_ij / rho_bar_ij,
//                                           mu_ij = u_ij . r_ij / (r_ij^2 + eta^2)
//                                           for approaching pairs (u_ij . r_ij < 0), 0 otherwise
//   delta-SPH (Molteni & Colagrossi 2009):  delta h c0 sum_j V_j psi_ij . grad_i W_ij,
//                                           psi_ij = 2 (rho_j - rho_i - rho_H) r_ji / r^2
//     with rho_H the hydrostatic density difference between j and i (Fourtakas et al. 2019), so that still water
//     is an equilibrium of the diffusion; the fluid starts from hydrostatic density.
//
// Walls (Adami, Hu & Adams 2012): wall pressure extrapolated from the fluid with the hydrostatic term, wall
// density from the inverse equation of state, the wall's prescribed velocity in the continuity equation and the
// no-slip extrapolated velocity in the viscous term.
#include <string>
#include <vector>

#include "solvers/weakly_compressible_scheme.hpp"

namespace isph {

template <int Dim>
class WcsphScheme : public WeaklyCompressibleScheme<Dim> {
 public:
  WcsphScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log)
      : WeaklyCompressibleScheme<Dim>(c, system, log) {}

  std::string name() const override { return "wcsph"; }

 private:
  void rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du) override;

  std::vector<Vec<Dim>> u_visc_;
};

}  // namespace isph
