#include "free_surface/free_surface.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "operators/sph_operators.hpp"

namespace isph {

namespace {

/// Marrone's umbrella test: true when no neighbour of i lies in the region above i along n.
template <int Dim>
bool umbrella_is_empty(const ParticleSystem<Dim>& s, std::size_t i, const Vec<Dim>& n) {
  const auto& p = s.particles;
  const double h = s.kernel.h();
  const Vec<Dim> target = p.position[i] + h * n;
  for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
    const std::int32_t j = s.neighbours().index[k];
    const Vec<Dim> r_ji = p.position[j] - p.position[i];
    const Vec<Dim> r_jt = p.position[j] - target;
    if (r_ji.norm() >= std::sqrt(2.0) * h) {
      if (r_jt.norm() < h) return false;
    } else {
      const double along = n.dot(r_jt);
      const double across = (r_jt - along * n).norm();
      if (across + std::abs(along) < h) return false;
    }
  }
  return true;
}

}  // namespace

template <int Dim>
std::int64_t detect_free_surface(ParticleSystem<Dim>& s, const Case::FreeSurface& parameters,
                                 FreeSurfaceFields<Dim>& out, double candidate_eigenvalue) {
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  out.div_r.assign(n, static_cast<double>(Dim));
  out.normal.assign(n, Vec<Dim>::Zero());
  out.correction.assign(n, Mat<Dim>::Identity());
  out.kernel_sum.assign(n, 0.0);
  out.near_surface.assign(n, 0);
  std::int64_t n_surface = 0;

#pragma omp parallel for schedule(static) reduction(+ : n_surface)
  for (std::int64_t i = 0; i < n; ++i) {
    p.free_surface[i] = 0;
    if (!is_fluid(p.kind[i])) continue;
    double div_r = 0.0, kernel_sum = s.volume(i) * s.kernel.value(0.0);
    Vec<Dim> grad_c = Vec<Dim>::Zero();
    Mat<Dim> moment = Mat<Dim>::Zero();
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      const double vj = s.volume(j);
      div_r -= vj * pair.r_ij.dot(pair.grad);
      grad_c += vj * pair.grad;
      kernel_sum += vj * pair.w;
      moment -= vj * pair.grad * pair.r_ij.transpose();
    }
    out.div_r[i] = div_r;
    out.kernel_sum[i] = kernel_sum;
    out.correction[i] = gradient_correction<Dim>(moment);
    const double norm = grad_c.norm();
    // |grad C| ~ 1/h at a surface and ~0 deep inside; only a normal with a clear direction is kept.
    if (norm > 1e-8 / s.kernel.h()) out.normal[i] = -grad_c / norm;
    bool surface = div_r < parameters.threshold;
    if (!surface && parameters.scan && norm > 1e-8 / s.kernel.h()) {
      Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig(0.5 * (moment + moment.transpose()), Eigen::EigenvaluesOnly);
      if (eig.eigenvalues().minCoeff() < candidate_eigenvalue)
        surface = umbrella_is_empty(s, static_cast<std::size_t>(i), out.normal[i]);
    }
    if (surface) {
      p.free_surface[i] = 1;
      ++n_surface;
    }
  }
  // Ghost copies must carry their source's flag: the PPE of a neighbour reads it.
  s.halo().update(p.free_surface, s.n_owned());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    bool near = p.free_surface[i] != 0;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i) && !near; ++k) {
      const std::int32_t j = s.neighbours().index[k];
      near = is_fluid(p.kind[j]) && p.free_surface[j];
    }
    out.near_surface[i] = near;
  }
  return n_surface;
}

template std::int64_t detect_free_surface<2>(ParticleSystem<2>&, const Case::FreeSurface&, FreeSurfaceFields<2>&,
                                             double);
template std::int64_t detect_free_surface<3>(ParticleSystem<3>&, const Case::FreeSurface&, FreeSurfaceFields<3>&,
                                             double);

}  // namespace isph
