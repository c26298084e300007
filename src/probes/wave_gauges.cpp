#include "probes/wave_gauges.hpp"

#include <algorithm>
#include <cmath>

namespace isph {

template <int Dim>
WaveGauges<Dim>::WaveGauges(const std::vector<Gauge>& gauges, const std::vector<WallGroup<Dim>>& groups) {
  for (const auto& g : gauges) {
    names_.push_back(g.name);
    Vec<Dim> x = Vec<Dim>::Zero();
    x[0] = g.x;
    if (Dim == 3) x[1] = g.y;
    points_.push_back(x);
    int k = -1;
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (groups[i].name == g.group) k = static_cast<int>(i);
    group_.push_back(k);
    column_.push_back(g.mode == "column");
  }
}

template <int Dim>
std::vector<double> WaveGauges<Dim>::sample(const ParticleSystem<Dim>& s, double t) const {
  const auto& p = s.particles;
  const int up = Dim - 1;
  const double lo = s.domain.lo[up], hi = s.domain.hi[up];
  const double step = 0.25 * s.dx;
  const auto n_samples = static_cast<std::size_t>(std::ceil((hi - lo) / step)) + 1;
  const double radius = s.kernel.support_radius();
  std::vector<double> values(points_.size(), lo);
  // Fluid and wall colour of every sample, interleaved, summed over processes in one reduction.
  std::vector<double> sums(2 * n_samples);
  std::vector<double> colour(n_samples);
  for (std::size_t g = 0; g < points_.size(); ++g) {
    std::fill(sums.begin(), sums.end(), 0.0);
    const bool moving = group_[g] >= 0;
    const RigidState<Dim> frame = moving ? s.groups[group_[g]].at(t) : RigidState<Dim>();
    for (std::size_t k = 0; k < n_samples; ++k) {
      Vec<Dim> x = points_[g], v, a;
      x[up] = hi - step * static_cast<double>(k);
      if (moving) frame.point(Vec<Dim>(x), x, v, a);
      if (!s.owns_point(x)) continue;  // summed on the rank owning the sample point only (as the probes)
      s.grid().for_each_candidate(x, [&](std::int32_t j) {
        const double r = (x - p.position[j]).norm();
        if (r < radius) sums[2 * k + (is_fluid(p.kind[j]) ? 0 : 1)] += s.volume(j) * s.kernel.value(r);
      });
    }
    s.comm.sum_in_place(sums);
    for (std::size_t k = 0; k < n_samples; ++k) colour[k] = sums[2 * k] / std::max(1.0 - sums[2 * k + 1], 0.05);
    // Sample k lies at hi - k step, so k = 0 is the top of the line. A surface is a pair (k - 1, k) with the
    // sample above dry and the one below wet; top mode takes the highest such pair, column mode the lowest one
    // above the lowest wet sample (the water on the bed).
    std::size_t surface = 0;  // index k of the wet sample of the chosen pair; 0: none found
    if (column_[g]) {
      std::size_t k = n_samples;
      while (k > 0 && colour[k - 1] < 0.5) --k;   // up through dry samples to the bed's water
      while (k > 1 && colour[k - 2] >= 0.5) --k;  // up through the water to its surface
      if (k > 1) surface = k - 1;
    } else {
      for (std::size_t k = 1; k < n_samples && surface == 0; ++k)
        if (colour[k] >= 0.5 && colour[k - 1] < 0.5) surface = k;
    }
    if (surface > 0) {
      const double z_k = hi - step * static_cast<double>(surface);
      const double fraction = (colour[surface] - 0.5) / (colour[surface] - colour[surface - 1]);
      values[g] = z_k + fraction * step;
    }
  }
  return values;
}

template class WaveGauges<2>;
template class WaveGauges<3>;

}  // namespace isph
