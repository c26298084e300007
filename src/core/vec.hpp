#pragma once
// Small fixed-size vectors and matrices for particle quantities. The spatial dimension is a compile-time
// parameter so that 2D and 3D share one code path and the compiler unrolls the component loops.
#include <Eigen/Dense>

namespace isph {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

/// An axis-aligned box [lo, hi].
template <int Dim>
struct Box {
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Zero();

  bool contains(const Vec<Dim>& x) const { return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all(); }
  /// Strictly inside, with a tolerance `eps` shrinking the box on every side.
  bool contains_strictly(const Vec<Dim>& x, double eps) const {
    return (x.array() > lo.array() + eps).all() && (x.array() < hi.array() - eps).all();
  }
  Vec<Dim> extent() const { return hi - lo; }
  double volume() const { return extent().prod(); }
};

}  // namespace isph
