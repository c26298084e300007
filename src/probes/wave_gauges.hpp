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
// the surface there. The line is sampled every dx/4 over the height of the domain and the reading is a z at which C
// falls through 1/2 going up, interpolated linearly between samples. Which crossing is the gauge's `mode`:
//   top     the highest one: airborne fluid (a splash, a jet, spray) above the water counts as surface;
//   column  the top of the water column standing on the bed: the first crossing going up from the bottom of the
//           domain, so fluid above a dry gap is ignored, as a surface-piercing wire gauge that measures its
//           continuously wetted length would (under an overturning wave: the lower surface of the air pocket).
// With one wet interval on the line the two modes read the same. A dry gauge (C < 1/2 everywhere) reads the bottom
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
  std::vector<bool> column_;      ///< mode column (the bed-attached surface) rather than top
};

}  // namespace isph
