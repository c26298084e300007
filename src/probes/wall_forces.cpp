#include "probes/wall_forces.hpp"

namespace isph {

template <int Dim>
std::vector<std::string> wall_force_columns(const ParticleSystem<Dim>& s) {
  static const char* axis[3] = {"x", "y", "z"};
  std::vector<std::string> columns;
  for (const auto& g : s.groups)
    for (int d = 0; d < Dim; ++d) columns.push_back(g.name + "_f" + axis[d]);
  return columns;
}

template <int Dim>
std::vector<double> wall_forces(ParticleSystem<Dim>& s, double t) {
  WallMotion<Dim> motion;
  wall_motion(s, t, motion);
  extrapolate_wall_pressure(s, motion);
  const auto& p = s.particles;
  std::vector<double> force(s.groups.size() * Dim, 0.0);
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (!is_fluid(p.kind[i])) continue;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      if (!is_wall(p.kind[j]) || p.group[j] < 0) continue;
      const Vec<Dim> r_ij = p.position[i] - p.position[j];
      const double r = r_ij.norm();
      if (!(r > 0.0)) continue;
      const Vec<Dim> f = s.volume(i) * s.volume(j) * (p.pressure[i] + p.pressure[j]) * s.kernel.gradient(r_ij, r);
      for (int d = 0; d < Dim; ++d) force[p.group[j] * Dim + d] += f[d];
    }
  }
  s.comm.sum_in_place(force);
  return force;
}

template std::vector<std::string> wall_force_columns<2>(const ParticleSystem<2>&);
template std::vector<std::string> wall_force_columns<3>(const ParticleSystem<3>&);
template std::vector<double> wall_forces<2>(ParticleSystem<2>&, double);
template std::vector<double> wall_forces<3>(ParticleSystem<3>&, double);

}  // namespace isph
