// Particle shifting (src/shifting/particle_shifting.hpp) on a disordered block of fluid in empty space, 2D: every
// side is a free surface. What the shift must do, whatever its coefficient:
//  - make the particle distribution more uniform: the spread of the kernel sum C over the interior drops (Lind et al.
//    2012: particles move down the gradient of C);
//  - move the particles next to the surface only along it (the normal part removed), and leave the surface
//    particles themselves in place with `free_surface: none`, without changing any other particle's shift;
//  - carry a uniform velocity unchanged (the Taylor step u += (dr . grad) u sees a zero gradient).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "free_surface/free_surface.hpp"
#include "geometry/scene.hpp"
#include "shifting/particle_shifting.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::ParticleSystem;
using isph::Vec;
using System = ParticleSystem<2>;

constexpr double dx = 0.01;
constexpr double length = 0.3;  // 30 x 30 particles
// dt such that D = A h |u| dt moves the deep particles by up to 0.068 dx (measured), below the cap of 0.1 dx: the
// test sees the Fickian shift, not its cap.
constexpr double dt = 1e-3;

/// The block [0, 0.3]^2 with every particle displaced by a uniform random offset of up to 0.15 dx per
/// coordinate (fixed seed), all moving with the uniform velocity u0; neighbours and free surface current.
struct DisorderedBlock {
  isph::Case c;
  System s;
  isph::FreeSurfaceFields<2> surface;
  std::vector<Vec<2>> start;
  Vec<2> u0{0.4, -0.3};

  explicit DisorderedBlock(const std::string& free_surface_mode)
      : c(isph::read_case_text("name: block\ndimension: 2\nparticle_spacing: 0.01\ntime: {end: 1.0}\n"
                               "shifting: {free_surface: " +
                                   free_surface_mode +
                                   "}\n"
                                   "geometry:\n  - {type: fluid_box, min: [0, 0], max: [0.3, 0.3]}\n",
                               "block.yaml")),
        s(c, isph::build_scene<2>(c)) {
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> offset(-0.15 * dx, 0.15 * dx);
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      s.particles.position[i] += Vec<2>(offset(random), offset(random));
      s.particles.velocity[i] = u0;
    }
    s.refresh_neighbours();
    isph::detect_free_surface(s, c.free_surface, surface);
    start = s.particles.position;
  }

  /// One shift of every particle, with the neighbour list of the present (start) positions.
  void shift() {
    s.refresh_neighbours();
    isph::shift_particles(s, surface.normal, dt, c.shifting);
  }

  /// Where particle i went in the shift.
  Vec<2> moved(std::size_t i) const { return s.particles.position[i] - start[i]; }

  /// Farther than two supports from every side: the support holds no surface particle and no cut.
  bool deep(std::size_t i) const {
    const double margin = 2.0 * s.kernel.support_radius();
    const Vec<2>& x = start[i];
    return x[0] > margin && x[0] < length - margin && x[1] > margin && x[1] < length - margin;
  }

  /// Whether a free-surface particle lies in the support of particle i (or i is one).
  bool touches_surface(std::size_t i) const {
    if (s.particles.free_surface[i]) return true;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      if (s.particles.free_surface[s.neighbours().index[k]]) return true;
    return false;
  }

  /// Standard deviation of C_i = sum_j V_j W_ij over the deep particles, at the present positions.
  double deep_kernel_sum_spread() {
    s.refresh_neighbours();
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      if (!deep(i)) continue;
      double c_i = s.volume(i) * s.kernel.value(0.0);
      for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
        const std::int32_t j = s.neighbours().index[k];
        c_i += s.volume(j) * s.kernel.value((s.particles.position[i] - s.particles.position[j]).norm());
      }
      sum += c_i;
      sum2 += c_i * c_i;
      ++n;
    }
    const double mean = sum / n;
    return std::sqrt(sum2 / n - mean * mean);
  }
};

}  // namespace

TEST_CASE("shifting makes a disordered block more uniform, moves surface neighbours only along the surface",
          "[shifting]") {
  DisorderedBlock b("tangential");
  const double spread_before = b.deep_kernel_sum_spread();
  b.shift();

  int n_near = 0, n_moved_deep = 0;
  for (std::size_t i = 0; i < b.s.n_owned(); ++i) {
    const Vec<2> dr = b.moved(i);
    // The cap of the shift (max_shift dx) holds for every particle.
    REQUIRE(dr.norm() <= b.c.shifting.max_shift * dx * (1.0 + 1e-12));
    if (b.touches_surface(i)) {
      ++n_near;
      // (I - n n^T) dr: the normal part is zero to round-off of the projection.
      INFO("particle at (" << b.start[i].transpose() << "), shift " << dr.transpose());
      REQUIRE(std::abs(b.surface.normal[i].dot(dr)) <= 1e-12 * dx);
    }
    if (b.deep(i)) n_moved_deep += dr.norm() > 1e-4 * dx;
    // A uniform velocity has a zero gradient: the Taylor step leaves it as it is, to round-off of the sums.
    REQUIRE((b.s.particles.velocity[i] - b.u0).norm() <= 1e-12);
  }
  CHECK(n_near > 0);
  CHECK(n_moved_deep > 0);

  // The spread of C drops. One shift of a few hundredths of dx against a disorder of 0.15 dx: measured
  // 0.0451 -> 0.0336 (-25%); at least 10% is required, so that a shift up the gradient (the spread grows), or one
  // ten times too small (about -2.5%), fails.
  const double spread_after = b.deep_kernel_sum_spread();
  INFO("spread of C over the deep particles: " << spread_before << " -> " << spread_after);
  CHECK(spread_after < 0.9 * spread_before);
}

TEST_CASE("free_surface: none leaves the surface particles in place and every other shift as it was", "[shifting]") {
  DisorderedBlock tangential("tangential"), none("none");
  REQUIRE(tangential.s.n_owned() == none.s.n_owned());
  tangential.shift();
  none.shift();
  int n_surface = 0;
  for (std::size_t i = 0; i < none.s.n_owned(); ++i) {
    const Vec<2> dr_none = none.moved(i);
    const Vec<2> dr_tangential = tangential.moved(i);
    if (none.s.particles.free_surface[i]) {
      ++n_surface;
      REQUIRE(dr_none.norm() == 0.0);
    } else {
      // Every shift comes from the positions before any particle moves: the same for the other particles.
      REQUIRE((dr_none - dr_tangential).norm() <= 1e-15);
    }
  }
  // The outer row of the 30 x 30 block: 116 particles, some more where the disorder thins the second row.
  CHECK(n_surface >= 116);
}

TEST_CASE("speed_floor: fluid at rest is shifted as if it moved at f times the largest speed", "[shifting]") {
  // Block `moving`: every particle at u0. Block `resting`: the same positions, every particle at rest except the
  // corner particle 0, which keeps u0, so the largest speed U = |u0| in both. D_i = A h max(|u_i|, f U) dt is linear
  // in the speed and no shift reaches the cap here (0.068 dx at most), so a resting deep particle's shift is exactly
  // f times its shift in `moving` (to round-off), and zero with f = 0 (Skillen's D = A h |u_i| dt).
  for (const double f : {0.0, 0.3}) {
    DisorderedBlock moving("tangential"), resting("tangential");
    moving.c.shifting.speed_floor = resting.c.shifting.speed_floor = f;
    for (std::size_t i = 1; i < resting.s.n_owned(); ++i) resting.s.particles.velocity[i] = Vec<2>::Zero();
    moving.shift();
    resting.shift();
    int n_deep = 0;
    for (std::size_t i = 1; i < resting.s.n_owned(); ++i) {
      if (!resting.deep(i)) continue;
      ++n_deep;
      const Vec<2> dr_moving = moving.moved(i);
      const Vec<2> dr_resting = resting.moved(i);
      INFO("f = " << f << ", particle at (" << resting.start[i].transpose() << ")");
      REQUIRE(dr_moving.norm() > 1e-4 * dx);
      REQUIRE((dr_resting - f * dr_moving).norm() <= 1e-12 * dx);
    }
    CHECK(n_deep > 0);
  }
}
