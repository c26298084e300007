#pragma once
// Weakly compressible SPH (book section 1.3.1), the comparison scheme.
//
//   equation of state (1-1):  p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma, gamma = 7   (or p = c0^2 (rho -
//   rho0)) continuity (1-17):        D rho_i/Dt = sum_j m_j (u_i - u_j) . grad_i W_ij + delta-SPH diffusion momentum
//   (1-15):          D u_i/Dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + nu lap(u) + g + f
//   artificial viscosity (1-18), Monaghan:  Pi_ij = -alpha h c0 mu_ij / rho_bar_ij,  mu_ij = u_ij . r_ij / (r_ij^2 +
//   eta^2)
//                                           for approaching pairs (u_ij . r_ij < 0), 0 otherwise
//   delta-SPH (Molteni & Colagrossi 2009):  delta h c0 sum_j V_j psi_ij . grad_i W_ij,  psi_ij = 2 (rho_j - rho_i -
//   rho_H) r_ji / r^2
//     with rho_H the hydrostatic density difference between j and i (Fourtakas et al. 2019), so that still water
//     is an equilibrium of the diffusion; the fluid starts from hydrostatic density (start()).
//
// Walls follow Adami, Hu & Adams (2012): wall pressure extrapolated from the fluid with the hydrostatic term, wall
// density from the inverse equation of state, no-slip wall velocity for the viscous term. Time integration is the
// two-stage predictor-corrector of Monaghan (1994) on the same neighbour list:
//
//   equation_of_state  p^n from rho^n; wall pressure and density (Adami)
//   rates              drho/dt, du/dt at t^n
//   half_step          rho, u, r to t^{n+1/2}; walls to r(t^{n+1/2})
//   equation_of_state  p^{n+1/2}, walls
//   rates              drho/dt, du/dt at t^{n+1/2}
//   full_step          rho, u from t^n with the midpoint rates; r with the average of u^n and u^{n+1}
//   equation_of_state  p^{n+1} of the fluid
//
// dt from the acoustic CFL, viscous and body-force limits.
#include <string>
#include <vector>

#include "boundary/wall_boundary.hpp"
#include "case/case.hpp"
#include "core/stage_log.hpp"
#include "fluid/equation_of_state.hpp"
#include "free_surface/free_surface.hpp"
#include "solvers/scheme.hpp"
#include "system/particle_system.hpp"

namespace isph {

template <int Dim>
class WcsphScheme : public Scheme<Dim> {
 public:
  WcsphScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log);

  std::string name() const override { return "wcsph"; }
  double time_step() const override;
  StepReport step(double t, double dt, std::int64_t step_index) override;
  void prepare_output(double t) override;
  std::string solver_description() const override;
  /// Start from hydrostatic density, so that still water is in equilibrium (see wcsph_scheme.cpp).
  void start() override;

  const EquationOfState& equation_of_state() const { return eos_; }

 private:
  /// Fluid pressure from density; wall pressure (Adami) and wall density at time t.
  void update_pressure(double t);
  /// Fluid pressure from density only.
  void update_fluid_pressure();
  /// Rates of change of density and velocity for the current state.
  void rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du);
  /// Keep the state at t^n and move fluid to t^{n+1/2} with the rates at t^n; walls to r(t + dt/2).
  void half_step(double t, double dt);
  /// Fluid from the kept state at t^n to t^{n+1} with the midpoint rates; walls to r(t + dt).
  void full_step(double t, double dt);

  struct Stages {
    StageLog::Stage equation_of_state, rates, half_step, full_step;
  };

  const Case& case_;
  ParticleSystem<Dim>& s_;
  StageLog& log_;
  Stages stages_;
  EquationOfState eos_;
  FreeSurfaceFields<Dim> surface_;
  WallMotion<Dim> motion_;
  std::vector<Vec<Dim>> u_visc_;
  std::vector<double> drho_, rho0_state_;
  std::vector<Vec<Dim>> du_, u0_state_, x0_state_;
};

}  // namespace isph
