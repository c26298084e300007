#include "probes/pressure_probes.hpp"

namespace isph {

template <int Dim>
PressureProbes<Dim>::PressureProbes(const std::vector<Probe>& probes, const std::vector<WallGroup<Dim>>& groups) {
  for (const auto& probe : probes) {
    names_.push_back(probe.name);
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = probe.position[d];
    points_.push_back(x);
    int g = -1;
    for (std::size_t k = 0; k < groups.size(); ++k)
      if (groups[k].name == probe.group) g = static_cast<int>(k);
    group_.push_back(g);
  }
}

template <int Dim>
std::vector<double> PressureProbes<Dim>::sample(const ParticleSystem<Dim>& s, double t) const {
  const auto& p = s.particles;
  const double radius = s.kernel.support_radius();
  // Per probe: the weighted pressure sum and the weight sum, summed over processes before dividing.
  std::vector<double> sums(2 * points_.size(), 0.0);
  for (std::size_t k = 0; k < points_.size(); ++k) {
    Vec<Dim> x = points_[k], v, a;
    if (group_[k] >= 0) s.groups[group_[k]].at(t).point(points_[k], x, v, a);
    // Only the rank that owns the probe point sums, over its owned particles and ghosts: every particle within a
    // support of the point is one of those there, and is counted once over all ranks.
    if (!s.owns_point(x)) continue;
    s.grid().for_each_candidate(x, [&](std::int32_t f) {
      if (!is_fluid(p.kind[f])) return;
      const Vec<Dim> d = x - p.position[f];
      const double r = d.norm();
      if (r >= radius) return;
      const double vw = s.volume(f) * s.kernel.value(r);
      sums[2 * k] += vw * (p.pressure[f] + s.rho0 * s.gravity.dot(d));
      sums[2 * k + 1] += vw;
    });
  }
  s.comm.sum_in_place(sums);
  std::vector<double> values(points_.size(), 0.0);
  for (std::size_t k = 0; k < points_.size(); ++k)
    if (sums[2 * k + 1] >= dry_threshold) values[k] = sums[2 * k] / sums[2 * k + 1];
  return values;
}

template class PressureProbes<2>;
template class PressureProbes<3>;

}  // namespace isph
