#include "collision/particle_collision.hpp"

namespace isph {

template <int Dim>
std::int64_t resolve_collisions(ParticleSystem<Dim>& s, const WallMotion<Dim>& motion,
                                const Case::Collision& parameters) {
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  // The velocities of neighbours on other ranks (and of periodic images) as they are now, after the projection.
  s.halo().update(p.velocity, s.n_owned());
  const double d_c = parameters.distance * s.dx;
  const double d_c2 = d_c * d_c;
  const double e = parameters.restitution;
  // Velocity changes are gathered from the velocities before any change (a Jacobi sweep), so the result does not
  // depend on the particle order and the loop runs in parallel.
  std::vector<Vec<Dim>> change(n, Vec<Dim>::Zero());
  std::int64_t n_collisions = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_collisions)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const Vec<Dim> r_ij = p.position[i] - p.position[j];
      const double r2 = r_ij.squaredNorm();
      if (r2 >= d_c2 || r2 == 0.0) continue;
      const bool wall = is_wall(p.kind[j]);
      const Vec<Dim> u_j = wall ? motion.velocity[j] : p.velocity[j];
      const Vec<Dim> normal = r_ij / std::sqrt(r2);
      const double approach = (p.velocity[i] - u_j).dot(normal);
      if (approach >= 0.0) continue;
      change[i] -= (wall ? 1.0 : 0.5) * (1.0 + e) * approach * normal;
      ++n_collisions;
    }
  }
  for (std::int64_t i = 0; i < n; ++i) p.velocity[i] += change[i];
  return n_collisions;
}

template std::int64_t resolve_collisions<2>(ParticleSystem<2>&, const WallMotion<2>&, const Case::Collision&);
template std::int64_t resolve_collisions<3>(ParticleSystem<3>&, const WallMotion<3>&, const Case::Collision&);

}  // namespace isph
