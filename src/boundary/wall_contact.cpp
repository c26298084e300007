#include "boundary/wall_contact.hpp"

namespace isph {

template <int Dim>
std::int64_t enforce_wall_contact(ParticleSystem<Dim>& s, const WallMotion<Dim>& motion) {
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  const double half = 0.5 * s.dx, reach2 = 0.75 * 0.75 * s.dx * s.dx;
  // Walls were just moved to their positions at the end of the step: their ghost copies must follow.
  s.halo().update_positions(p.position, s.n_owned());
  std::int64_t n_moved = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_moved)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    double deepest = 0.0;
    std::int32_t wall = -1;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t w = s.neighbours().index[k];
      if (!is_wall(p.kind[w])) continue;
      const Vec<Dim>& normal = motion.normal[w];
      if (!(normal.squaredNorm() > 0.0)) continue;
      const Vec<Dim> r_iw = p.position[i] - p.position[w];
      const double along = r_iw.dot(normal);
      if ((r_iw - along * normal).squaredNorm() > reach2) continue;
      const double depth = half - along;
      // A particle crosses a face by at most one step's displacement, which the advection limit keeps below
      // C_u h (0.33 dx at the defaults). A depth of a spacing or more is a wall particle of a face on the other
      // side of a thin wall (a wall_box less than a support thick, whose far side's normals point away): moving
      // the particle onto that face would carry it through the wall.
      if (depth >= s.dx) continue;
      if (depth > deepest) {
        deepest = depth;
        wall = w;
      }
    }
    if (wall < 0) continue;
    const Vec<Dim>& normal = motion.normal[wall];
    p.position[i] += deepest * normal;
    const double into = (p.velocity[i] - motion.velocity[wall]).dot(normal);
    if (into < 0.0) p.velocity[i] -= into * normal;
    ++n_moved;
  }
  return n_moved;
}

template std::int64_t enforce_wall_contact<2>(ParticleSystem<2>&, const WallMotion<2>&);
template std::int64_t enforce_wall_contact<3>(ParticleSystem<3>&, const WallMotion<3>&);

}  // namespace isph
