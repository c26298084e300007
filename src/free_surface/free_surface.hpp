#pragma once
// Free-surface detection in two stages.
//
// 1. Divergence of position (Lee et al. 2008):  div(r)_i = -sum_j V_j r_ij . grad_i W_ij  is close to Dim inside the
//    fluid and drops to about Dim/2 on a flat surface. Wall particles are counted, so fluid lying on a wall is not
//    flagged. div(r)_i < threshold (free_surface.threshold; 1.5 in 2D, 2.4 in 3D) marks a surface particle.
// 2. Umbrella scan (Marrone et al. 2010, J. Comput. Phys. 229:3652), for the particles stage 1 leaves
//    unflagged whose moment matrix M_i = sum_j V_j grad_i W_ij (r_j - r_i)^T has its smallest eigenvalue below
//    0.75 (a cut support): with n_i the outward normal and T = r_i + h n_i, the particle is on the surface unless
//    some neighbour j (fluid or wall) lies in the umbrella-shaped region above it,
//        |r_j - r_i| >= sqrt(2) h  and  |r_j - T| < h,    or
//        |r_j - r_i| <  sqrt(2) h  and  |(r_j - T)_perp| + |n . (r_j - T)| < h.
//    This catches what div(r) misses where walls fill part of the support: the toe of a dam-break front running
//    along the floor, or a jet touching a wall. (free_surface.scan turns it off.)
//
// The outward unit normal n_i = -grad C_i / |grad C_i|, C_i = sum_j V_j W_ij (fluid and walls), comes from the same
// loop; surface pressure and particle shifting use it.
#include <cstdint>
#include <vector>

#include "case/case.hpp"
#include "core/vec.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// lambda_min(M_i) below this makes a particle a candidate of the umbrella scan.
inline constexpr double scan_candidate_eigenvalue = 0.75;

template <int Dim>
struct FreeSurfaceFields {
  std::vector<double> div_r;       ///< divergence of position, per owned particle (walls: Dim)
  std::vector<Vec<Dim>> normal;    ///< outward unit normal (zero where undefined)
  std::vector<double> kernel_sum;  ///< C_i = sum_j V_j W_ij over fluid and walls, self included
  /// whether a surface particle lies in the support (the support is cut by the surface)
  std::vector<std::uint8_t> near_surface;
  /// Kernel-gradient correction L_i = M_i^{-1} (sph_operators.hpp) of every owned particle, from the same sums;
  /// the ISPH pressure gradient reuses it at the same positions (the divergence in the PPE source is uncorrected).
  std::vector<Mat<Dim>> correction;
};

/// Flag surface particles in `s.particles.free_surface` (owned and ghosts), fill `out`, and return the local number
/// flagged.
template <int Dim>
std::int64_t detect_free_surface(ParticleSystem<Dim>& s, const Case::FreeSurface& parameters,
                                 FreeSurfaceFields<Dim>& out, double candidate_eigenvalue = scan_candidate_eigenvalue);

}  // namespace isph
