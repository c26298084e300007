#pragma once
// Radial smoothing kernels W(r, h) with their normalisation in 2D and 3D.
//
//   Wendland C2     (Wendland 1995): W = a_d (1 - q/2)^4 (2q + 1),              0 <= q < 2
//   cubic B-spline  (Monaghan & Lattanzio 1985): a_d (1 - 1.5 q^2 + 0.75 q^3)  for q < 1, a_d/4 (2 - q)^3 for q < 2
//   quintic spline  (Morris, Fox & Zhu 1997): a_d [(3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5], terms dropped when negative
//
// with q = r/h. The kernel type is chosen at run time (case file key kernel.type); the branch is the same for
// every pair and costs nothing measurable next to the memory traffic of a neighbour loop.
#include <string>

#include "core/vec.hpp"

namespace isph {

enum class KernelType { wendland_c2, cubic_spline, quintic_spline };

KernelType parse_kernel_type(const std::string& name);  // throws InputError
std::string kernel_type_name(KernelType type);

template <int Dim>
class Kernel {
 public:
  Kernel(KernelType type, double h);

  KernelType type() const { return type_; }
  double h() const { return h_; }
  /// Radius beyond which W and its gradient vanish (2h or 3h).
  double support_radius() const { return support_radius_; }

  /// W(r).
  double value(double r) const;
  /// dW/dr (<= 0). grad_i W_ij = dW/dr(r_ij) r_ij / r_ij.
  double derivative(double r) const;

  /// grad_i W(r_i - r_j) given r_ij = r_i - r_j and r = |r_ij| > 0.
  Vec<Dim> gradient(const Vec<Dim>& r_ij, double r) const { return (derivative(r) / r) * r_ij; }

  /// Support radius in units of h for a kernel type.
  static double support_in_h(KernelType type) { return type == KernelType::quintic_spline ? 3.0 : 2.0; }

 private:
  KernelType type_;
  double h_;
  double inv_h_;
  double support_q_;
  double support_radius_;
  double norm_;  ///< normalisation a_d / h^Dim
};

}  // namespace isph
