#include "system/particle_system.hpp"

namespace isph {

namespace {

template <int Dim>
std::array<bool, Dim> periodic_axes(const Case& c) {
  std::array<bool, Dim> periodic{};
  for (int d = 0; d < Dim; ++d) periodic[d] = d < static_cast<int>(c.periodic.size()) && c.periodic[d] != 0;
  return periodic;
}

}  // namespace

template <int Dim>
ParticleSystem<Dim>::ParticleSystem(const Case& c, Scene<Dim> scene, Communicator communicator)
    : particles(std::move(scene.particles)),
      groups(std::move(scene.groups)),
      domain(scene.domain),
      tank_interiors(std::move(scene.tank_interiors)),
      periodic(periodic_axes<Dim>(c)),
      kernel(parse_kernel_type(c.kernel.type), c.h()),
      comm(communicator),
      dx(c.particle_spacing),
      rho0(c.fluid.density),
      nu(c.fluid.viscosity),
      fluid_height(scene.fluid_height),
      fluid_top(scene.fluid_top),
      search_(domain, periodic, kernel.support_radius(), c.neighbours.reorder_interval, comm,
              partition_options_from_petsc()) {
  for (int d = 0; d < Dim; ++d) {
    gravity[d] = c.gravity[d];
    body_force[d] = c.body_force[d];
  }
  // Every rank generated the whole scene: keep this rank's share.
  search_.distribute(particles);
}

template class ParticleSystem<2>;
template class ParticleSystem<3>;

}  // namespace isph
