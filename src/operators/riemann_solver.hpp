#pragma once
// The one-dimensional Riemann problem between the two particles of a pair, solved with the linearised (acoustic)
// solver of Zhang, Hu & Adams (2017, J. Comput. Phys. 335:605-620), which is the Roe-type numerical flux of the book's
// eq. (1-26) for the barotropic Euler equations linearised about the pair average.
//
// Along the line from particle i to particle j, with the unit vector e_ij = (r_j - r_i) / |r_j - r_i|, the left
// state is i's and the right state j's: (rho_L, U_L, p_L) = (rho_i, u_i . e_ij, p_i), (rho_R, U_R, p_R) =
// (rho_j, u_j . e_ij, p_j). Linearised about rho_bar = (rho_L + rho_R)/2, c_bar = (c_L + c_R)/2, the system
//
//     d/dt [p]   +   [0                 rho_bar c_bar^2] d/dx [p]  =  0          (1-24), s = (p, U)
//          [U]       [1/rho_bar         0              ]      [U]
//
// has the flux Jacobian A of (1-27) with eigenvalues -c_bar, +c_bar and eigenvectors (-Z, 1), (Z, 1), where
// Z = rho_bar c_bar is the acoustic impedance. The flux (1-26), f~ = (f_L + f_R)/2 - sum_k |lambda_k| dw_k e_k / 2,
// is f(s*) at the interface state
//
//     U* = (U_L + U_R)/2 + (p_L - p_R) / (2 Z)
//     p* = (p_L + p_R)/2 + beta Z (U_L - U_R) / 2
//
// which is also the exact solution of the linear (acoustic) Riemann problem. beta = 1 is the full Roe
// dissipation. Zhang et al. (2017, eq. 16) found it too dissipative for flows at low Mach number and limit it,
//
//     beta = min(eta max(U_L - U_R, 0) / c_bar, 1)                                       (low-dissipation limiter)
//
// with eta = 3: no dissipation where the pair separates (U_L < U_R), dissipation growing with the square of the
// approach speed, up to the acoustic value Z (U_L - U_R)/2 for approach speeds of c_bar / eta and more. The limiter
// acts on p* only (the momentum equation); U* keeps the full acoustic dissipation, which acts as a density diffusion
// in the continuity equation (Zhang et al. 2017).
//
// Swapping i and j reverses e_ij, so U_L and U_R become -U_R and -U_L: p* is unchanged and U* changes sign, and the
// interface velocity vector u* = U* e_ij + (u_bar - (u_bar . e_ij) e_ij) is the same seen from either particle.
#include <algorithm>

namespace isph {

/// One side of the pair's Riemann problem: density, velocity along e_ij, pressure and sound speed.
struct RiemannState {
  double rho, u, p, c;
};

/// The state at the interface: velocity along e_ij and pressure.
struct InterfaceState {
  double u, p;
};

/// How much of the acoustic dissipation the pressure p* keeps (the case keys riemann.limiter and
/// riemann.limiter_coefficient).
struct RiemannLimiter {
  enum class Type { low_dissipation, none };
  Type type = Type::low_dissipation;
  double coefficient = 3.0;  ///< eta of Zhang et al. (2017)

  /// beta for the approach speed du = U_L - U_R and the mean sound speed c.
  double beta(double du, double c) const {
    if (type == Type::none) return 1.0;
    return std::min(coefficient * std::max(du, 0.0) / c, 1.0);
  }
};

/// The linearised Riemann solver above (Zhang et al. 2017; the flux (1-26) of the acoustic system).
inline InterfaceState linearised_riemann(const RiemannState& l, const RiemannState& r, const RiemannLimiter& limiter) {
  const double c = 0.5 * (l.c + r.c);
  const double z = 0.5 * (l.rho + r.rho) * c;
  const double du = l.u - r.u;
  return {0.5 * (l.u + r.u) + 0.5 * (l.p - r.p) / z, 0.5 * (l.p + r.p) + 0.5 * limiter.beta(du, c) * z * du};
}

}  // namespace isph
