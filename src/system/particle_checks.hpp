#pragma once
// The checks after every step: a NaN or Inf in any field stops the run with the particle named; so does a fluid
// particle outside the domain, unless the case says `domain.outside: delete`, which removes it (its id is never
// reused) and counts it.
#include <cstdint>

#include "system/particle_system.hpp"

namespace isph {

/// Check the owned particles after step `step` (time t). Throws RunError naming the step, time and particle.
/// With `delete_outside`, fluid particles outside the domain are removed (ghosts are dropped first); returns how
/// many were removed on all processes.
template <int Dim>
std::int64_t check_particles(ParticleSystem<Dim>& s, bool delete_outside, std::int64_t step, double t);

}  // namespace isph
