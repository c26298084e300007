#pragma once
// What the two weakly compressible schemes (WCSPH, solvers/wcsph_scheme.hpp; Riemann-SPH,
// solvers/riemann_scheme.hpp) share: the pressure comes from the density through the equation of state (1-1), the
// fluid starts from its hydrostatic density, walls follow Adami, Hu & Adams (2012), and the state is advanced by
// the two-stage predictor-corrector of Monaghan (1994) on one neighbour list per step:
//
//   equation_of_state  p^n from rho^n; wall pressure and density (Adami)
//   rates              drho/dt, du/dt at t^n                                   <- the scheme's own pair interactions
//   half_step          rho, u, r to t^{n+1/2}; walls to r(t^{n+1/2})
//   equation_of_state  p^{n+1/2}, walls
//   rates              drho/dt, du/dt at t^{n+1/2}
//   full_step          rho, u from t^n with the midpoint rates; r with the average of u^n and u^{n+1}
//   equation_of_state  p^{n+1} of the fluid
//
// dt from the acoustic CFL C_c h / (c0 + max|u|) and the incompressible (velocity, viscous, force) limits. A
// derived scheme supplies only rates(): continuity and momentum for the current state, which this class has
// brought up to date (fluid and wall pressure, wall density, the wall motion of the current time in motion_).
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
class WeaklyCompressibleScheme : public Scheme<Dim> {
 public:
  double time_step() const override;
  StepReport step(double t, double dt, std::int64_t step_index) override;
  void prepare_output(double t) override;
  std::string solver_description() const override;
  /// Start from hydrostatic density, so that still water is in equilibrium (see weakly_compressible_scheme.cpp).
  void start() override;

  const EquationOfState& equation_of_state() const { return eos_; }

 protected:
  WeaklyCompressibleScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log);

  /// The scheme's pair interactions: rates of change of density and velocity of every owned fluid particle for the
  /// current state (entries of wall particles are ignored). Called with the fluid and wall pressures, the wall
  /// densities and motion_ up to date for the current positions and time.
  virtual void rates(std::vector<double>& drho, std::vector<Vec<Dim>>& du) = 0;

  const Case& case_;
  ParticleSystem<Dim>& s_;
  const EquationOfState eos_;
  /// Prescribed velocity and acceleration of the wall particles at the time of the current rates.
  WallMotion<Dim> motion_;

 private:
  /// Fluid pressure from density; wall pressure (Adami) and wall density at time t.
  void update_pressure(double t);
  /// Fluid pressure from density only.
  void update_fluid_pressure();
  /// Keep the state at t^n and move fluid to t^{n+1/2} with the rates at t^n; walls to r(t + dt/2).
  void half_step(double t, double dt);
  /// Fluid from the kept state at t^n to t^{n+1} with the midpoint rates; walls to r(t + dt).
  void full_step(double t, double dt);

  struct Stages {
    StageLog::Stage equation_of_state, rates, half_step, full_step;
  };

  StageLog& log_;
  Stages stages_;
  FreeSurfaceFields<Dim> surface_;
  std::vector<double> drho_, rho0_state_;
  std::vector<Vec<Dim>> du_, u0_state_, x0_state_;
};

}  // namespace isph
