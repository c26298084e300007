#pragma once
// Particle collision model (Koshizuka, Nobe & Oka 1998; Lee et al. 2011, Comput. Methods Appl. Mech. Engrg.
// 200:1113), the MPS
// safeguard against particles approaching each other, or a wall, closer than a fraction of the spacing.
//
// For every pair closer than d_c = distance * dx that is still approaching (u_ij . r_ij < 0), the normal part of
// the relative velocity is reversed with a restitution coefficient e: the fluid particle's velocity changes by
// -(1 + e) (u_ij . n) n times its share (1/2 against another fluid particle, 1 against a wall, whose velocity is
// prescribed). Momentum is conserved between fluid particles.
//
// Why ISPH needs it: the projection enforces a divergence-free velocity but never corrects positions, and on
// disordered particle sets its discrete projection operator is not a contraction; clustered particles and
// particles entering a wall then feed spurious pressure peaks that grow (docs/theory.md, "stability"). The
// collision step acts only on those pairs and leaves a regular flow untouched.
#include <cstdint>
#include <vector>

#include "boundary/wall_boundary.hpp"
#include "case/case.hpp"
#include "core/vec.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// Apply the collision model to the owned fluid velocities; returns the number of pairs that collided (this
/// process).
template <int Dim>
std::int64_t resolve_collisions(ParticleSystem<Dim>& s, const WallMotion<Dim>& motion,
                                const Case::Collision& parameters);

}  // namespace isph
