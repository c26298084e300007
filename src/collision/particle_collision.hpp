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
// particles entering a wall then feed spurious pressure peaks that grow (docs/theory.md, "stability"). It is not a
// rarely used safety net (measured, docs/theory.md "Collisions cannot be turned off" and "The collision distance
// carries the pressure's smoothness"): it acts on 1.2% of the fluid particles per step in the dam break at dx = 5 mm
// (0.3% at 2.5 mm), the standing wave blows up without it, and with d_c = 0.7 dx instead of 0.8 the collisions fall
// tenfold but the wall probes' pressure is two to five times as noisy.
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
