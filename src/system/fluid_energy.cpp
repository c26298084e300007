#include "system/fluid_energy.hpp"

#include <cstdint>
#include <vector>

namespace isph {

template <int Dim>
FluidEnergy fluid_energy(const ParticleSystem<Dim>& s) {
  const auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  double kinetic = 0.0, potential = 0.0;
  // Only the gravity's potential: a body force (a channel's drive) has none in a periodic box.
#pragma omp parallel for schedule(static) reduction(+ : kinetic, potential)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    kinetic += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    potential -= p.mass[i] * s.gravity.dot(p.position[i]);
  }
  std::vector<double> sums{kinetic, potential};
  s.comm.sum_in_place(sums);  // one reduction for both
  return {sums[0], sums[1]};
}

template FluidEnergy fluid_energy<2>(const ParticleSystem<2>&);
template FluidEnergy fluid_energy<3>(const ParticleSystem<3>&);

}  // namespace isph
