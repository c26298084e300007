#include "kernels/kernel.hpp"

#include <cmath>

#include "core/error.hpp"

namespace isph {

KernelType parse_kernel_type(const std::string& name) {
  if (name == "wendland_c2") return KernelType::wendland_c2;
  if (name == "cubic_spline") return KernelType::cubic_spline;
  if (name == "quintic_spline") return KernelType::quintic_spline;
  throw InputError("kernel.type: unknown kernel '" + name + "' (one of wendland_c2, cubic_spline, quintic_spline)");
}

std::string kernel_type_name(KernelType type) {
  switch (type) {
    case KernelType::wendland_c2:
      return "wendland_c2";
    case KernelType::cubic_spline:
      return "cubic_spline";
    case KernelType::quintic_spline:
      return "quintic_spline";
  }
  return "unknown";
}

namespace {

// Normalisation constants a_d such that the integral of W over R^d is 1 (before dividing by h^d).
double normalisation(KernelType type, int dim) {
  const double pi = M_PI;
  switch (type) {
    case KernelType::wendland_c2:
      return dim == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
    case KernelType::cubic_spline:
      return dim == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi;
    // Morris et al. (1997) give 3/(359 pi) in 3D; the integral of the polynomial over R^3 is 120 pi exactly.
    case KernelType::quintic_spline:
      return dim == 2 ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi);
  }
  return 0.0;
}

inline double pow4(double x) { return (x * x) * (x * x); }
inline double pow5(double x) { return pow4(x) * x; }

}  // namespace

template <int Dim>
Kernel<Dim>::Kernel(KernelType type, double h)
    : type_(type),
      h_(h),
      inv_h_(1.0 / h),
      support_q_(support_in_h(type)),
      support_radius_(support_q_ * h),
      norm_(normalisation(type, Dim) / std::pow(h, Dim)) {
  ISPH_VERIFY(h > 0.0, "kernel smoothing length h = " << h);
}

template <int Dim>
double Kernel<Dim>::value(double r) const {
  // Compare r itself with the support radius so that W(support_radius()) is exactly 0 whatever the rounding of r/h.
  if (r >= support_radius_) return 0.0;
  const double q = r * inv_h_;
  switch (type_) {
    case KernelType::wendland_c2: {
      const double s = 1.0 - 0.5 * q;
      return norm_ * pow4(s) * (2.0 * q + 1.0);
    }
    case KernelType::cubic_spline: {
      if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
      const double s = 2.0 - q;
      return norm_ * 0.25 * s * s * s;
    }
    case KernelType::quintic_spline: {
      double w = pow5(3.0 - q);
      if (q < 2.0) w -= 6.0 * pow5(2.0 - q);
      if (q < 1.0) w += 15.0 * pow5(1.0 - q);
      return norm_ * w;
    }
  }
  return 0.0;
}

template <int Dim>
double Kernel<Dim>::derivative(double r) const {
  if (r >= support_radius_) return 0.0;
  const double q = r * inv_h_;
  const double scale = norm_ * inv_h_;
  switch (type_) {
    case KernelType::wendland_c2: {
      // d/dq [(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3
      const double s = 1.0 - 0.5 * q;
      return -5.0 * scale * q * s * s * s;
    }
    case KernelType::cubic_spline: {
      if (q < 1.0) return scale * (-3.0 * q + 2.25 * q * q);
      const double s = 2.0 - q;
      return -0.75 * scale * s * s;
    }
    case KernelType::quintic_spline: {
      double d = -5.0 * pow4(3.0 - q);
      if (q < 2.0) d += 30.0 * pow4(2.0 - q);
      if (q < 1.0) d -= 75.0 * pow4(1.0 - q);
      return scale * d;
    }
  }
  return 0.0;
}

template class Kernel<2>;
template class Kernel<3>;

}  // namespace isph
