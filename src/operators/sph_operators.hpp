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
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>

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

/// A pair's share of the kernel sum's change when the pair separates by `step` (dt u_ij over a drift), beyond the
/// first-order term that the divergence (1-9) accounts for: V_j [W(|r_ij + step|) - W_ij - step . grad_i W_ij].
/// Summed over j it is about (dt^2 / 2) sum_j V_j (u_ij . grad)^2 W_ij; for a uniform velocity gradient it is the
/// kernel sum's answer to det(I + dt grad u) != 1 (pressure_solver.drift_remainder, docs/theory.md).
template <int Dim>
double drift_remainder_pair(const Kernel<Dim>& kernel, const PairGeometry<Dim>& pair, double volume_j,
                            const Vec<Dim>& step) {
  return volume_j * (kernel.value((pair.r_ij + step).norm()) - pair.w - step.dot(pair.grad));
}

/// eta^2 of eqs. (1-7) and (1-8).
inline double laplacian_eta2(double h) { return 0.01 * h * h; }

/// The kernel-gradient correction L_i from the moment matrix M_i = sum_j V_j grad_i W_ij (r_j - r_i)^T, blended
/// towards no correction where the support empties. With M = V diag(lambda) V^T (its symmetric part),
///   L = V diag(f(lambda_k)) V^T,  f(lambda) = 1 / lambda                                  for lambda >= lambda_b,
///                                 f(lambda) = 1 + (1 / lambda_b - 1) max(lambda, 0) / lambda_b   below,
/// the exact inverse (L M = I, a gradient exact for linear fields) wherever every eigenvalue reaches lambda_b =
/// `blend_eigenvalue`, in full support and on a surface or wall particle; along a direction in which a splash
/// particle has almost no neighbours f falls linearly to 1, where the inverse would amplify noise. f is continuous,
/// so a particle whose support thins does not switch its gradient from one step to the next (the earlier rule,
/// L = I as soon as the smallest eigenvalue fell below 0.2, jumped from 1/0.2 to 1 in that direction and dropped
/// the correction in the others as well).
template <int Dim>
Mat<Dim> gradient_correction(const Mat<Dim>& moment, double blend_eigenvalue = 0.2) {
  const Mat<Dim> m = 0.5 * (moment + moment.transpose());
  // Almost every particle has every eigenvalue above lambda_b: the plain inverse. M - lambda_b I is then positive
  // definite, which a Cholesky factorisation tells far more cheaply than the eigenvalues (the iterative symmetric
  // eigensolver was 3.6% of a 640k-particle step, measured with perf).
  if (Eigen::LLT<Mat<Dim>>(m - blend_eigenvalue * Mat<Dim>::Identity()).info() == Eigen::Success) return m.inverse();
  Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig(m);
  Vec<Dim> f;
  for (int k = 0; k < Dim; ++k) {
    const double lambda = eig.eigenvalues()[k];
    f[k] = lambda >= blend_eigenvalue ? 1.0 / lambda
                                      : 1.0 + (1.0 / blend_eigenvalue - 1.0) * std::max(lambda, 0.0) / blend_eigenvalue;
  }
  return eig.eigenvectors() * f.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace isph
