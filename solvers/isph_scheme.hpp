#pragma once
// Projection ISPH (Cummins & Rudman 1999; book section 1.3.2), with positions frozen during the projection as in
// Lind et al. (2012), in a drift-kick-drift (Stormer-Verlet) step from t^n to t^{n+1}:
//
//   drift_to_midpoint()    r^{n+1/2} = r^n + (dt/2) u^n, walls at t + dt/2; then the neighbour list for r^{n+1/2}
//   detect_free_surface()  div(r) test and umbrella scan, outward normals, kernel-gradient corrections
//   predict()              u* = u^n + dt (nu lap(u^n) + g + f)                     book (1-2), Morris (1-7)
//   assemble_ppe()         lap(p^{n+1}) = (rho/dt) div(u*), p = 0 on the surface    book (1-6), (1-8), (1-9)
//   solve_ppe()            PETSc KSP (GMRES + BoomerAMG by default), options prefix ppe_
//   correct()              u^{n+1} = u* - (dt/rho) grad(p^{n+1})                    book (1-3)
//   advance()              collisions, then r^{n+1} = r^{n+1/2} + (dt/2) u^{n+1}, walls at t + dt
//   shift()                optional Fickian particle shifting, Lind et al. (2012)
//
// Everything between the drifts is evaluated at r^{n+1/2}, so the step is second order in dt and symmetric in
// time (the position update is the average (u^n + u^{n+1})/2 of the second-order scheme).
//
// Each stage is a PETSc log event (core/stage_log.hpp). docs/theory.md gives every equation with its source.
#include <memory>
#include <vector>

#include "boundary/wall_boundary.hpp"
#include "case/case.hpp"
#include "core/stage_log.hpp"
#include "free_surface/free_surface.hpp"
#include "solvers/ppe_assembly.hpp"
#include "solvers/pressure_solver.hpp"
#include "solvers/scheme.hpp"
#include "system/particle_system.hpp"

namespace isph {

template <int Dim>
class IsphScheme : public Scheme<Dim> {
 public:
  IsphScheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log);

  std::string name() const override { return "isph"; }
  double time_step() const override;
  StepReport step(double t, double dt, std::int64_t step_index) override;
  void prepare_output(double t) override;
  std::string solver_description() const override { return solver_.description(); }

  // The stages, in the order step() runs them; public so that tests can drive them one at a time
  // (tests/test_isph_stages.cpp).
  /// r^{n+1/2} = r^n + (dt/2) u^n for the fluid; walls placed where their motion puts them at t + dt/2.
  void drift_to_midpoint(double t, double dt);
  std::int64_t detect_free_surface();
  /// u*; `t` is the time of the present positions (the midpoint in step()).
  void predict(double t, double dt);
  void assemble_ppe(double dt);
  /// Solve the PPE into the particles' pressure; throws RunError (naming the step) when it does not converge.
  PpeSolveResult solve_ppe(std::int64_t step_index);
  void correct(double dt);
  /// Collisions, then the second half of the drift from the midpoint (`t` is t^n); returns the number of
  /// colliding pairs.
  std::int64_t advance(double t, double dt);
  /// The ISPH step rebuilds its neighbours at the midpoint.
  bool rebuilds_neighbours() const override { return true; }
  void shift(double dt);

  const PpeSystem& ppe() const { return ppe_; }
  const std::vector<Vec<Dim>>& u_star() const { return ppe_input_.u_star; }
  const FreeSurfaceFields<Dim>& surface_fields() const { return surface_; }

 private:
  /// The Dirichlet pressure of every surface particle and the density-invariance source of every interior one.
  void compute_ppe_sources(double dt);
  /// R_i, the kernel sum's change over the coming drift beyond its first-order term (pressure_solver.drift_remainder).
  double drift_remainder_of(std::int64_t i, double dt) const;

  struct Stages {
    StageLog::Stage neighbours, free_surface, predict, assemble, solve, correct, advance, shift;
  };

  const Case& case_;
  ParticleSystem<Dim>& s_;
  StageLog& log_;
  Stages stages_;
  PressureSolver solver_;

  FreeSurfaceFields<Dim> surface_;
  WallMotion<Dim> motion_;
  std::vector<Vec<Dim>> u_visc_;  ///< velocities seen by the viscous term (no-slip walls)
  PpeInput<Dim> ppe_input_;       ///< u* (walls: virtual u*), wall accelerations, surface pressures, sources
  double lattice_kernel_sum_;     ///< C0, the kernel sum of the undisturbed lattice
  std::vector<PetscScalar> p_rows_;
  PpeSystem ppe_;
  std::int64_t n_wall_contacts_ = 0;  ///< particles the last advance() moved back onto a wall face
};

}  // namespace isph
