#pragma once
// Solid walls made of fixed (or prescribed-motion) wall particles, after Adami, Hu & Adams (2012, J. Comput.
// Phys. 231:7057), "a generalized wall boundary condition for SPH".
//
// Wall particles never move with the fluid; they give fluid particles near a wall a full kernel support. Their
// field values are extrapolated from the fluid around them, by Shepard interpolation over fluid neighbours f:
//
//   velocity (no-slip, for viscous terms):  u_w = 2 v_w - sum_f u_f W_wf / sum_f W_wf             (Adami eq. 22-23)
//   pressure:  p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf] / sum_f W_wf            (Adami eq. 27)
//
// with v_w, a_w the prescribed wall velocity and acceleration and r_wf = r_w - r_f. The pressure term carries the
// hydrostatic (and wall-acceleration) pressure gradient through the wall, so that a fluid at rest sees no net
// force from its wall neighbours. How the ISPH pressure equation uses the same idea is in docs/theory.md.
#include <vector>

#include "core/vec.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// Prescribed wall velocity and acceleration of every owned wall particle (zero for fixed walls).
template <int Dim>
struct WallMotion {
  std::vector<Vec<Dim>> velocity;
  std::vector<Vec<Dim>> acceleration;
};

/// Velocity and acceleration of every wall particle at time t from its group's prescribed motion (fluid entries are
/// left zero); with `move`, wall particles are also placed at their position r(t).
template <int Dim>
void wall_motion(ParticleSystem<Dim>& s, double t, WallMotion<Dim>& motion, bool move = false);

/// No-slip velocity of wall particles for viscous sums: `u_wall[w] = 2 v_w - u~_w`; fluid entries are copied
/// from the fluid velocity. Result has an entry per particle (ghosts included).
template <int Dim>
void extrapolate_wall_velocity(const ParticleSystem<Dim>& s, const WallMotion<Dim>& motion,
                               std::vector<Vec<Dim>>& u_visc);

/// Adami pressure of every wall particle, written to s.particles.pressure (fluid values untouched); a wall
/// particle with no fluid neighbour gets zero.
template <int Dim>
void extrapolate_wall_pressure(ParticleSystem<Dim>& s, const WallMotion<Dim>& motion);

}  // namespace isph
