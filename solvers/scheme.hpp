#pragma once
// The interface every time-integration scheme implements. The driver (Simulation) owns the loop:
//
//     update neighbours -> dt = scheme.time_step() -> scheme.step(dt) -> checks, probes, frames
//
// and a scheme implements one step as a readable list of stages (see IsphScheme::step). A scheme whose step
// evaluates its forces at other positions than r^n (ISPH's midpoint step) rebuilds the neighbour list itself and
// says so (rebuilds_neighbours()); the driver then refreshes it only for outputs.
#include <cstdint>
#include <string>

namespace isph {

/// What a step reports for log.csv and the progress line.
struct StepReport {
  std::int64_t ksp_iterations = 0;
  double ksp_residual = 0.0;
  std::int64_t n_surface = 0;
  std::int64_t n_collisions = 0;     ///< pairs the collision safety net acted on (this process)
  std::int64_t n_wall_contacts = 0;  ///< particles moved back onto a wall face (this process)
};

template <int Dim>
class Scheme {
 public:
  virtual ~Scheme() = default;
  virtual std::string name() const = 0;
  /// Largest stable time step for the current state.
  virtual double time_step() const = 0;
  /// Advance the particles from t to t + dt. Unless rebuilds_neighbours(), the neighbours are up to date for the
  /// current positions.
  virtual StepReport step(double t, double dt, std::int64_t step_index) = 0;
  /// Whether step() builds the neighbour lists it needs itself (and leaves them stale for the new positions).
  virtual bool rebuilds_neighbours() const { return false; }
  /// Bring derived fields (wall pressure, free-surface flags) up to date for output at time t and the current
  /// positions.
  virtual void prepare_output(double t) = 0;
  /// Prepare the initial state of a fresh run (never called on a restart, whose frame holds the state).
  virtual void start() {}
  /// Human-readable description of the pressure solver, for the log.
  virtual std::string solver_description() const { return ""; }
};

}  // namespace isph
