#pragma once
// Pairwise building blocks of the SPH operators, with the sign conventions of docs/theory.md:
//   r_ij = r_i - r_j,  V_j = m_j / rho_j,  grad_i W_ij = W'(r) r_ij / r,  so r_ij . grad_i W_ij = r W'(r) < 0.
//
//   Laplacian, Cummins & Rudman / book eq. (1-8):
//       lap(f)_i = sum_j 2 V_j (f_i - f_j) F_ij,      F_ij = (r_ij . grad_i W_ij) / (r_ij^2 + eta^2) < 0
//   Morris viscous term, book eq. (1-7) with uniform nu:
//       nu lap(u)_i = sum_j 2 nu V_j F_ij (u_i - u_j)
//   divergence, book eq. (1-9):
//       div(u)_i = sum_j V_j (u_j - u_i) . grad_i W_ij
//   gradient, difference form with the kernel-gradient correction of Bonet & Lok (1999):
//       grad(f)_i = L_i sum_j V_j (f_j - f_i) grad_i W_ij,  L_i = [sum_j V_j grad_i W_ij (r_j - r_i)^T]^{-1}
//   which is exact for linear f wherever L_i exists, including at the free surface and next to walls.
#include <Eigen/Eigenvalues>

#include "core/vec.hpp"
#include "kernels/kernel.hpp"

namespace isph {

/// Geometry of one particle pair, computed once and used by every operator in a loop.
template <int Dim>
struct PairGeometry {
  Vec<Dim> r_ij;  ///< r_i - r_j
  double r;       ///< |r_ij|
  Vec<Dim> grad;  ///< grad_i W_ij
  double w;       ///< W_ij

  PairGeometry(const Kernel<Dim>& kernel, const Vec<Dim>& xi, const Vec<Dim>& xj) : r_ij(xi - xj) {
    r = r_ij.norm();
    w = kernel.value(r);
    // Coincident particles (r = 0) exert no gradient: grad W vanishes at the kernel centre.
    grad = r > 0.0 ? kernel.gradient(r_ij, r) : Vec<Dim>::Zero();
  }

  /// F_ij of the Laplacian (1-8), with eta^2 = 0.01 h^2 keeping it finite for close pairs.
  double laplacian_factor(double eta2) const { return r_ij.dot(grad) / (r * r + eta2); }
};

/// eta^2 of eqs. (1-7) and (1-8).
inline double laplacian_eta2(double h) { return 0.01 * h * h; }

/// The kernel-gradient correction L_i from the moment matrix M_i = sum_j V_j grad_i W_ij (r_j - r_i)^T.
/// M_i is symmetric and close to the identity in full support; where its smallest eigenvalue falls below
/// `min_eigenvalue` (a splash particle with a few neighbours on one side) the correction would amplify noise,
/// so the uncorrected operator (L = I) is used instead.
template <int Dim>
Mat<Dim> gradient_correction(const Mat<Dim>& moment, double min_eigenvalue = 0.2) {
  const Mat<Dim> m = 0.5 * (moment + moment.transpose());
  Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig(m, Eigen::EigenvaluesOnly);
  if (eig.eigenvalues().minCoeff() < min_eigenvalue) return Mat<Dim>::Identity();
  return m.inverse();
}

}  // namespace isph
