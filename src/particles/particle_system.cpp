#include "particles/particle_system.hpp"

namespace isph {

template <int Dim>
ParticleSystem<Dim>::ParticleSystem(const Case& c, Scene<Dim> scene, Communicator communicator)
    : particles(std::move(scene.particles)),
      groups(std::move(scene.groups)),
      domain(scene.domain),
      tank_interiors(std::move(scene.tank_interiors)),
      kernel(parse_kernel_type(c.kernel.type), c.h()),
      comm(communicator),
      dx(c.particle_spacing),
      rho0(c.fluid.density),
      nu(c.fluid.viscosity),
      fluid_height(scene.fluid_height),
      fluid_top(scene.fluid_top),
      reorder_interval(c.neighbours.reorder_interval) {
  for (int d = 0; d < Dim; ++d) {
    gravity[d] = c.gravity[d];
    body_force[d] = c.body_force[d];
    periodic[d] = d < static_cast<int>(c.periodic.size()) && c.periodic[d] != 0;
  }
}

template <int Dim>
Box<Dim> ParticleSystem<Dim>::grid_box() const {
  // Ghosts lie up to one support outside periodic faces.
  Box<Dim> b = domain;
  const double r = kernel.support_radius();
  for (int d = 0; d < Dim; ++d)
    if (periodic[d]) {
      b.lo[d] -= r;
      b.hi[d] += r;
    }
  return b;
}

template <int Dim>
void ParticleSystem<Dim>::update_neighbours(std::int64_t step) {
  const double radius = kernel.support_radius();
  particles.remove_ghosts();
  if (reorder_interval > 0 && step % reorder_interval == 0) {
    // Sorting by cell (row-major) makes every neighbour loop stream through memory and keeps the PPE matrix
    // narrow-banded; a counting sort is O(N).
    grid.build(grid_box(), radius, particles.position, particles.size());
    particles.permute(grid.sorted());
    ++reorder_count;
  }
  halo.build(particles, domain, periodic, radius);
  grid.build(grid_box(), radius, particles.position, particles.size());
  build_neighbour_list(grid, particles.position, particles.n_owned(), radius, neighbours);
}

template class ParticleSystem<2>;
template class ParticleSystem<3>;

}  // namespace isph
