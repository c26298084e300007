#include "shifting/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

#include "operators/sph_operators.hpp"

namespace isph {

template <int Dim>
double shift_particles(ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& normal, double dt,
                       const Case::Shifting& parameters) {
  auto& p = s.particles;
  const auto n = static_cast<std::int64_t>(s.n_owned());
  const double h = s.kernel.h();
  const double w_dx = s.kernel.value(s.dx);
  const double cap = parameters.max_shift * s.dx;
  std::vector<Vec<Dim>> shift(n, Vec<Dim>::Zero());
  const bool shift_surface = parameters.free_surface == "tangential";
  double largest = 0.0;
  // Ghosts must carry their sources' positions and velocities after this step's advection, as owned neighbours do.
  s.halo().update_positions(p.position, s.n_owned());
  s.halo().update(p.velocity, s.n_owned());

  // The speed floor f U (U: the fluid's largest speed, over all processes; f = 0 by default). With D_i = A h |u_i| dt
  // alone, fluid that is strained while it moves slowly is hardly shifted, and its lattice follows the strain: at
  // the foot of the collapsing dam-break column (dx = 5 mm) the rows close to 0.78 dx by t = 0.4 s, and pairs there
  // make 45% of all collisions to t = 0.6 s (docs/theory.md, "The shifting speed floor").
  // Without a floor (the default) neither the pass nor the reduction is needed; f is the same on every process.
  double floor = 0.0;
  if (parameters.speed_floor > 0.0) {
    double fastest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : fastest)
    for (std::int64_t i = 0; i < n; ++i)
      if (is_fluid(p.kind[i])) fastest = std::max(fastest, p.velocity[i].norm());
    floor = parameters.speed_floor * s.comm.max(fastest);
  }

  // Pass 1: the shift of every fluid particle, from the positions before any particle moves.
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    const double diffusion = parameters.coefficient * h * std::max(floor, p.velocity[i].norm()) * dt;
    if (!(diffusion > 0.0)) continue;
    if (p.free_surface[i] && !shift_surface) continue;
    Vec<Dim> grad_c = Vec<Dim>::Zero();
    bool near_surface = p.free_surface[i] != 0;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      const double ratio = pair.w / w_dx;
      grad_c += s.volume(j) * (1.0 + parameters.tensile_correction * ratio * ratio * ratio * ratio) * pair.grad;
      near_surface |= is_fluid(p.kind[j]) && p.free_surface[j];
    }
    Vec<Dim> dr = -diffusion * grad_c;
    if (near_surface) {
      const Vec<Dim>& nrm = normal[i];
      dr -= nrm.dot(dr) * nrm;
    }
    const double length = dr.norm();
    if (length > cap) dr *= cap / length;
    shift[i] = dr;
    largest = std::max(largest, std::min(length, cap) / s.dx);
  }

  // "interior": no Taylor step for a particle with wall neighbours. Its gradient has fluid neighbours on one side
  // only, and the corrected one-sided gradient of the velocity the projection has just made carries that
  // velocity's particle-scale noise into the next step's divergence: on the dam break at dx = 10 mm (means of four
  // or five runs) the Taylor step everywhere made the wall probes' pressure 2.0-2.3 x as noisy at p1-p3 as without
  // it next to walls. Without it anywhere the noise is 14-25% lower still, but the standing wave's odd mode grows
  // two to three times faster (docs/theory.md).
  // "none": every particle keeps its velocity; the error u(r + dr) - u(r) is of the order of the shift times the
  // velocity gradient (dr ~ 0.01-0.1 dx per step).
  const bool taylor = parameters.velocity_correction != "none";
  const bool near_walls_too = parameters.velocity_correction == "all";
  const auto next_to_wall = [&](std::int64_t i) {
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      if (is_wall(p.kind[s.neighbours().index[k]])) return true;
    return false;
  };
  // Pass 2: velocity gradients at the old positions (kernel-corrected, fluid neighbours), then move.
  std::vector<Vec<Dim>> u_new(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    u_new[i] = p.velocity[i];
    if (!taylor || !is_fluid(p.kind[i]) || shift[i].squaredNorm() == 0.0) continue;
    if (!near_walls_too && next_to_wall(i)) continue;
    Mat<Dim> grad_u = Mat<Dim>::Zero();  // grad_u(a, b) = d u_a / d x_b
    Mat<Dim> moment = Mat<Dim>::Zero();
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      if (!is_fluid(p.kind[j])) continue;
      const PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      const double vj = s.volume(j);
      grad_u += vj * (p.velocity[j] - p.velocity[i]) * pair.grad.transpose();
      moment -= vj * pair.grad * pair.r_ij.transpose();
    }
    // grad_u as built is sum V (u_j - u_i) grad W^T = G M, with G the true gradient; undo M on the right.
    grad_u = grad_u * gradient_correction<Dim>(moment).transpose();
    u_new[i] = p.velocity[i] + grad_u * shift[i];
  }
  for (std::int64_t i = 0; i < n; ++i) {
    if (!is_fluid(p.kind[i])) continue;
    p.position[i] += shift[i];
    p.velocity[i] = u_new[i];
  }
  return largest;
}

template double shift_particles<2>(ParticleSystem<2>&, const std::vector<Vec<2>>&, double, const Case::Shifting&);
template double shift_particles<3>(ParticleSystem<3>&, const std::vector<Vec<3>>&, double, const Case::Shifting&);

}  // namespace isph
