#pragma once
// Riemann-SPH (book section 1.3.3), the second weakly compressible comparison scheme: every pair interaction solves a
// one-dimensional Riemann problem along the line between the two particles (src/operators/riemann_solver.hpp), after
// Zhang, Hu & Adams (2017, J. Comput. Phys. 335:605-620). The equation of state, the hydrostatic start, the Adami
// walls and the predictor-corrector are those of WCSPH (solvers/weakly_compressible_scheme.hpp); what is this
// scheme's own are the pair interactions of rates():
//
//   continuity:  D rho_i/Dt = 2 rho_i sum_j V_j (u_i - u*_ij) . grad_i W_ij
//   momentum:    D u_i/Dt   = -2 sum_j m_j p*_ij / (rho_i rho_j) grad_i W_ij + nu lap(u)_i + g + f
//
// with (U*, p*) the interface state of the pair's linearised Riemann problem (the flux (1-26)) and
// u*_ij = U* e_ij + (u_bar - (u_bar . e_ij) e_ij), e_ij = (r_j - r_i)/|r_j - r_i|. Without dissipation
// (U* = U_bar, p* = p_bar) these are the book's discrete equations (1-14); the dissipation p* - p_bar is Monaghan's
// Pi_ij of (1-15) with a signal speed from the Riemann problem, U* - U_bar a density diffusion (see docs/theory.md).
//
// Left and right states (reconstruction). The states are the particles' own (first order, as in Zhang et al. 2017,
// whose limiter replaces a higher-order reconstruction) except for a hydrostatic reconstruction to the pair's midpoint,
//   p_L = p_i - rho_bar g . r_ij / 2,   p_R = p_j + rho_bar g . r_ij / 2    (r_ij = r_i - r_j),
// which leaves p_bar unchanged and removes the hydrostatic part of p_L - p_R, so that still water is an equilibrium
// of the continuity dissipation (the same reason WCSPH's delta-SPH diffuses only the dynamic density, Fourtakas et
// al. 2019). Towards a wall particle the gradient is rho_bar (g - a_w), the one Adami's wall pressure carries.
//
// Walls: a wall neighbour's pressure and density are Adami's (shared with WCSPH). Its velocity in the Riemann problem
// is the fluid particle's own velocity reflected across the wall in the wall's frame, u_w = u_i - 2 ((u_i - v_w) . n_i)
// n_i, with n_i the unit vector towards the wall from the kernel gradient of the wall particles around i: the wall
// is the impermeable, reflecting boundary of the Riemann problem (Zhang et al. 2017 reflect the fluid velocity per
// pair), and a particle sliding along it sees no jump, so the Riemann dissipation adds no friction; no slip comes
// from the laminar viscous term with Adami's extrapolated velocity, as in WCSPH. Measured on the dam break at
// dx = 20 mm: reflecting the whole velocity (no slip in the Riemann problem too) slowed the surge front by 8% at
// t = 0.4 s against WCSPH and ISPH.
#include <string>
#include <vector>

#include "operators/riemann_solver.hpp"
#include "solvers/weakly_compressible_scheme.hpp"

namespace isph {

template <int Dim>
class RiemannScheme : public WeaklyCompressibleScheme<Dim> {
 public:
  RiemannScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log);

  std::string name() const override { return "riemann"; }
  std::string solver_description() const override;

 private:
  void rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du) override;
  /// Unit normal towards the wall of every owned fluid particle with wall neighbours (zero otherwise):
  /// n_i = sum_w V_w grad_i W_iw / |...|.
  void wall_normals();

  RiemannLimiter limiter_;
  bool reconstruct_;
  std::vector<Vec<Dim>> u_visc_, normal_;
  std::vector<double> sound_;
};

}  // namespace isph
