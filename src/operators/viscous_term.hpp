#pragma once
// The laminar viscous term of Morris, Fox & Zhu (1997), book eq. (1-7) with uniform nu:
//
//     nu lap(u)_i = sum_j 2 nu V_j F_ij (u_i - u_j),   F_ij = (r_ij . grad_i W_ij) / (r_ij^2 + eta^2)
//
// It is evaluated pair by pair inside each scheme's own neighbour loop (ISPH's predictor, WCSPH's momentum
// rates), so it is written once here as the contribution of one neighbour. Wall neighbours take the no-slip
// velocity of extrapolate_wall_velocity() (boundary/wall_boundary.hpp).
#include "core/vec.hpp"
#include "operators/sph_operators.hpp"

namespace isph {

/// Contribution of neighbour j (volume v_j, velocity u_j) to nu lap(u)_i.
template <int Dim>
Vec<Dim> viscous_term_pair(const PairGeometry<Dim>& pair, double nu, double v_j, double eta2, const Vec<Dim>& u_i,
                           const Vec<Dim>& u_j) {
  return (2.0 * nu * v_j * pair.laplacian_factor(eta2)) * (u_i - u_j);
}

}  // namespace isph
