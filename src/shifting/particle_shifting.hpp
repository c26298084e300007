#pragma once
// Particle shifting (book section 4.8), the Fickian form of Lind et al. (2012, J. Comput. Phys. 231:1499) with the
// diffusion coefficient of Skillen et al. (2013):
//
//     dr_s,i = -D_i grad C_i,   C_i = sum_j V_j W_ij (fluid and wall j),   D_i = A h max(|u_i|, f U) dt
//
// with U the fluid's largest speed in the step and f = `speed_floor`. The default f = 0 is Skillen's D = A h |u_i| dt;
// f > 0 shifts fluid that is slow but strained as if it moved at f U (f = 1 would be Lind's fixed D = A C_u h^2 per
// step under the CFL limit, which crowds the surface band). docs/theory.md, "The shifting speed floor": f = 0.3
// removes the collisions at the foot of a collapsing column, but makes runs far more sensitive to round-off.
//
// Particles drift down concentration gradients, which undoes the clustering and voids a purely
// divergence-free projection lets accumulate, and pushes fluid off walls it gets too close to. The gradient
// includes Lind's tensile-instability term, grad C_i = sum_j V_j (1 + R (W_ij / W(dx))^4) grad_i W_ij, R = 0.2.
//
// At the free surface grad C is dominated by the missing half-support; shifting along it would spread the surface
// outwards, so on surface particles and on their neighbours only the tangential part is kept,
// dr = (I - n n^T) dr_s (Lind et al. 2012, sec. 3.2); `free_surface: none` leaves the surface particles
// themselves in place (their neighbours still get the tangential shift), which halves the spurious growth of a
// progressive wave (docs/theory.md, "Shifting the free-surface particles"). Every shift is capped at
// `max_shift` dx. The velocity is carried to the new position by a first-order Taylor step, u_i += (dr . grad) u_i
// (Lind et al.), on the particles `velocity_correction` selects: by default those without wall neighbours (the .cpp
// says why).
#include <vector>

#include "case/case.hpp"
#include "core/vec.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// Shift the owned fluid particles. `normal` and the free-surface flags must be current (FreeSurfaceFields);
/// returns the largest shift applied, in units of dx (this process).
template <int Dim>
double shift_particles(ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& normal, double dt,
                       const Case::Shifting& parameters);

}  // namespace isph
