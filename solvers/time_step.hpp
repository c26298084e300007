#pragma once
// Time-step limits (Morris, Fox & Zhu 1997; Monaghan 1992):
//
//   dt <= C_u h / max|u|           advection (CFL)
//   dt <= C_nu h^2 / nu            explicit viscous term
//   dt <= C_f sqrt(h / max|f|)     body force
//   dt <= C_c h / (c0 + max|u|)    acoustic (weakly compressible schemes only)
//
// The constants come from the case file (time.cfl, time.viscous_number, time.force_number, wcsph.acoustic_cfl).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "case/case.hpp"
#include "core/error.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// Largest fluid speed over all processes.
template <int Dim>
double max_fluid_speed(const ParticleSystem<Dim>& s) {
  double u2 = 0.0;
  const auto& p = s.particles;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (is_fluid(p.kind[i])) u2 = std::max(u2, p.velocity[i].squaredNorm());
  return s.comm.max(std::sqrt(u2));
}

/// The incompressible limits (advection, viscosity, body force) and the case's dt_max.
template <int Dim>
double incompressible_time_step(const ParticleSystem<Dim>& s, const Case::Time& t) {
  const double inf = std::numeric_limits<double>::infinity();
  const double h = s.kernel.h();
  const double u = max_fluid_speed(s);
  const double f = (s.gravity + s.body_force).norm();
  double dt = t.dt_max > 0.0 ? t.dt_max : inf;
  if (u > 0.0) dt = std::min(dt, t.cfl * h / u);
  if (s.nu > 0.0) dt = std::min(dt, t.viscous_number * h * h / s.nu);
  if (f > 0.0) dt = std::min(dt, t.force_number * std::sqrt(h / f));
  return dt;
}

/// The step actually taken from t: the scheme's `dt`, shortened to land exactly on `next_stop` (the next output or
/// the end time). Within `stop_lookahead` steps of the stop the remainder is split into equal steps, so that no
/// step is shorter than 90% of dt: the ISPH pressure carries the part of the PPE source that removes the
/// divergence and density errors left by the previous step, which scales as 1/dt and 1/dt^2, so a step cut to half
/// (the earlier rule, a remainder under two steps split in two) put a spike of several kPa into the probes at
/// every frame of the dam break (docs/theory.md). Throws RunError when the result falls below time.dt_min (the
/// flow is blowing up).
inline double step_towards(double dt, double t, double next_stop, const Case::Time& limits, std::int64_t step) {
  constexpr double stop_lookahead = 10.0;
  const double to_stop = next_stop - t;
  if (to_stop <= dt) {
    dt = to_stop;
  } else if (to_stop <= stop_lookahead * dt) {
    dt = to_stop / std::ceil(to_stop / dt);
  }
  if (!(dt >= limits.dt_min)) {
    std::ostringstream msg;
    msg << "step " << step << ", t = " << t << " s: the time step " << dt
        << " s fell below time.dt_min = " << limits.dt_min << " s (the flow is blowing up, or dt_min is too large)";
    throw RunError(msg.str());
  }
  return dt;
}

}  // namespace isph
