#pragma once
// No penetration, geometrically: after the position update no fluid particle may lie beyond the wall face. The
// face lies half a spacing in front of the first layer of wall particles, along their normals (geometry/scene.cpp
// places the first wall layer and the first fluid layer dx/2 on either side of it). A free-surface particle that
// runs into a wall has a prescribed pressure, so the pressure equation cannot push it back; this constraint is
// what keeps it out, and it is a safety net for every other particle.
//
// For each fluid particle i and each wall neighbour w whose normal line passes within 0.75 dx of i (so that
// the faces of other sides of a corner are not mistaken for this one), the depth behind w's face is
//     d_iw = (r_w + (dx/2) n_w - r_i) . n_w.
// If the largest d_iw is positive the particle is moved back onto the face along that n_w, and the part of its
// velocity relative to the wall that points into the wall is removed (a perfectly inelastic contact). A depth of dx
// or more is not a contact: one step never carries a particle that far behind a face, and such a w belongs to the
// far face of a wall thinner than a kernel support (e.g. the obstacle of cases/dam_break_3d.yaml at dx = 0.04),
// whose normal points away from the particle.
#include <cstdint>

#include "boundary/wall_boundary.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// Apply the constraint to the owned fluid particles; `motion` holds the walls' velocity and normal at the present
/// time. Returns how many particles were moved back (this process).
template <int Dim>
std::int64_t enforce_wall_contact(ParticleSystem<Dim>& s, const WallMotion<Dim>& motion);

}  // namespace isph
