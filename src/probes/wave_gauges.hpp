#pragma once
// Wave gauges: the free-surface elevation at a fixed horizontal position, written to gauges.csv as
// `time,<gauge names>` (docs/output.md).
//
// Method: along the vertical line through the gauge, the kernel-smoothed fluid colour
//     C(z) = sum_f V_f W(|x(z) - r_f|)
// is 1 inside the fluid (about 1.01 on a lattice) and falls to 0 across the surface, passing 1/2 where the
// fluid's volume ends: a particle row at height z_top represents fluid up to z_top + dx/2, which is where C = 1/2
// for a flat surface. Next to a wall the fluid fills only part of the support, so C is divided by the part the
// walls leave free, C / (1 - C_wall), C_wall the same sum over wall particles; a gauge on a wall face then reads
// the surface there. The gauge reads the highest z at which C crosses 1/2, found by sampling the line every dx/4
// from the top of the domain down and interpolating linearly. A dry gauge (C < 1/2 everywhere) reads the bottom
// of the domain. The samples are summed over all processes before the search, so the reading is the same on all.
// A gauge with a `group` is a line fixed in that wall group's frame (a gauge in a moving tank): its samples move
// and tilt with the group and the reading is the elevation in the group's frame at t = 0.
#include <string>
#include <vector>

#include "case/case.hpp"
#include "system/particle_system.hpp"

namespace isph {

template <int Dim>
class WaveGauges {
 public:
  WaveGauges(const std::vector<Gauge>& gauges, const std::vector<WallGroup<Dim>>& groups);

  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

  /// Surface elevation at every gauge for the current state at time t (vertical coordinate, metres; for a gauge
  /// attached to a wall group, in that group's frame).
  std::vector<double> sample(const ParticleSystem<Dim>& s, double t) const;

 private:
  std::vector<std::string> names_;
  std::vector<Vec<Dim>> points_;  ///< horizontal position; the vertical component is unused
  std::vector<int> group_;        ///< wall group the gauge moves with, -1 for none
};

}  // namespace isph
