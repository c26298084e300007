#pragma once
// Pressure probes at fixed points (typically on a wall), written to probes.csv as `time,p1,p2,...`.
//
// Method: a Shepard (normalised kernel) interpolation over the fluid particles f within one kernel support of the
// probe point x, with each particle's pressure carried to x by the hydrostatic gradient:
//
//     p(x) = sum_f V_f [p_f + rho0 g . (x - r_f)] W(x - r_f) / sum_f V_f W(x - r_f)
//
// This is the same extrapolation the wall treatment uses (Adami et al. 2012), so a probe on a wall face reads the
// pressure the wall particles there carry. Where the kernel-weighted fluid volume sum_f V_f W is below 0.1 (a
// full support gives 1, a wall face about 0.5) the probe is dry and reads 0. A probe with a `group` is given in that
// wall group's frame at t = 0 and moves with it (a pressure sensor on a paddle or in a moving tank).
#include <string>
#include <vector>

#include "case/case.hpp"
#include "system/particle_system.hpp"

namespace isph {

template <int Dim>
class PressureProbes {
 public:
  PressureProbes(const std::vector<Probe>& probes, const std::vector<WallGroup<Dim>>& groups);

  std::size_t size() const { return points_.size(); }
  const std::vector<std::string>& names() const { return names_; }

  /// Probe pressures for the current state at time t (a probe attached to a wall group moves with it), the same on
  /// every process.
  std::vector<double> sample(const ParticleSystem<Dim>& s, double t) const;

  /// Weighted fluid volume below which a probe reads 0.
  static constexpr double dry_threshold = 0.1;

 private:
  std::vector<std::string> names_;
  std::vector<Vec<Dim>> points_;
  std::vector<int> group_;  ///< wall group the probe is attached to, -1 for none
};

}  // namespace isph
