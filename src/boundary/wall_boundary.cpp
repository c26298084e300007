#include "boundary/wall_boundary.hpp"

namespace isph {

template <int Dim>
void wall_motion(ParticleSystem<Dim>& s, double t, WallMotion<Dim>& motion, bool move) {
  auto& p = s.particles;
  const std::size_t n = s.n_owned();
  motion.velocity.assign(n, Vec<Dim>::Zero());
  motion.acceleration.assign(n, Vec<Dim>::Zero());
  motion.normal.assign(p.wall_normal.begin(), p.wall_normal.begin() + n);
  std::vector<RigidState<Dim>> states;
  for (const auto& g : s.groups) states.push_back(g.at(t));
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_wall(p.kind[i]) || p.group[i] < 0 || !s.groups[p.group[i]].motion) continue;
    Vec<Dim> r;
    states[p.group[i]].point(p.reference[i], r, motion.velocity[i], motion.acceleration[i]);
    motion.normal[i] = states[p.group[i]].direction(p.wall_normal[i]);
    if (move) {
      p.position[i] = r;
      p.velocity[i] = motion.velocity[i];
    }
  }
  s.halo().update(motion.velocity, n);
  s.halo().update(motion.acceleration, n);
  s.halo().update(motion.normal, n);
}

template <int Dim>
void extrapolate_wall_velocity(const ParticleSystem<Dim>& s, const WallMotion<Dim>& motion,
                               std::vector<Vec<Dim>>& u_visc) {
  const auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  u_visc.assign(p.velocity.begin(), p.velocity.end());
#pragma omp parallel for schedule(static)
  for (std::int64_t w = 0; w < n; ++w) {
    if (!is_wall(p.kind[w])) continue;
    double sum_w = 0.0;
    Vec<Dim> sum_u = Vec<Dim>::Zero();
    for (auto k = s.neighbours().begin(w); k < s.neighbours().end(w); ++k) {
      const std::int32_t f = s.neighbours().index[k];
      if (!is_fluid(p.kind[f])) continue;
      const double wf = s.kernel.value((p.position[w] - p.position[f]).norm());
      sum_w += wf;
      sum_u += wf * p.velocity[f];
    }
    u_visc[w] = sum_w > 0.0 ? Vec<Dim>(2.0 * motion.velocity[w] - sum_u / sum_w) : motion.velocity[w];
  }
  s.halo().update(u_visc, s.n_owned());
}

template <int Dim>
void extrapolate_wall_pressure(ParticleSystem<Dim>& s, const WallMotion<Dim>& motion) {
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t w = 0; w < n; ++w) {
    if (!is_wall(p.kind[w])) continue;
    double sum_w = 0.0, sum_p = 0.0;
    for (auto k = s.neighbours().begin(w); k < s.neighbours().end(w); ++k) {
      const std::int32_t f = s.neighbours().index[k];
      if (!is_fluid(p.kind[f])) continue;
      const Vec<Dim> r_wf = p.position[w] - p.position[f];
      const double wf = s.kernel.value(r_wf.norm());
      const Vec<Dim> gradient = wall_pressure_gradient(p.density[f], s.gravity, motion.acceleration[w],
                                                       motion.normal[w], p.pressure_gradient[f]);
      sum_w += wf;
      sum_p += wf * (p.pressure[f] + gradient.dot(r_wf));
    }
    p.pressure[w] = sum_w > 0.0 ? sum_p / sum_w : 0.0;
  }
  s.halo().update(p.pressure, s.n_owned());
}

template void wall_motion<2>(ParticleSystem<2>&, double, WallMotion<2>&, bool);
template void wall_motion<3>(ParticleSystem<3>&, double, WallMotion<3>&, bool);
template void extrapolate_wall_velocity<2>(const ParticleSystem<2>&, const WallMotion<2>&, std::vector<Vec<2>>&);
template void extrapolate_wall_velocity<3>(const ParticleSystem<3>&, const WallMotion<3>&, std::vector<Vec<3>>&);
template void extrapolate_wall_pressure<2>(ParticleSystem<2>&, const WallMotion<2>&);
template void extrapolate_wall_pressure<3>(ParticleSystem<3>&, const WallMotion<3>&);

}  // namespace isph
