// Neighbour search (src/neighbours/): the cell-linked list and neighbour list against a brute-force O(N^2) search,
// and the periodic ghosts of src/neighbours/halo.hpp against a brute-force minimum-image search.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "case/case.hpp"
#include "geometry/scene.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::Box;
using isph::Vec;

/// `n` random points: most inside `box`, a fraction `outside` scattered over the box enlarged by 30% on every side
/// (the grid clamps those into its boundary cells), a few exactly on the faces and corners of the box, and a few
/// exact duplicates (a distance of zero must still count as a neighbour).
template <int Dim>
std::vector<Vec<Dim>> random_points(std::size_t n, const Box<Dim>& box, double outside, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec<Dim>> x;
  x.reserve(n);
  const Vec<Dim> extent = box.extent();
  while (x.size() < n) {
    Vec<Dim> y;
    const double kind = unit(rng);
    for (int d = 0; d < Dim; ++d) {
      if (kind < outside) {
        y[d] = box.lo[d] - 0.3 * extent[d] + 1.6 * extent[d] * unit(rng);
      } else if (kind < outside + 0.01) {
        y[d] = unit(rng) < 0.5 ? box.lo[d] : box.hi[d];  // faces, edges and corners
      } else {
        y[d] = box.lo[d] + extent[d] * unit(rng);
      }
    }
    x.push_back(y);
    if (kind > 0.995 && x.size() < n) x.push_back(y);  // a duplicate
  }
  return x;
}

/// Neighbours of i within `radius` (strictly closer, as build_neighbour_list), excluding i, by testing all pairs.
template <int Dim>
std::vector<std::vector<std::int32_t>> brute_force_neighbours(const std::vector<Vec<Dim>>& x, std::size_t n_query,
                                                              double radius) {
  std::vector<std::vector<std::int32_t>> out(n_query);
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < n_query; ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && (x[i] - x[j]).squaredNorm() < r2) out[i].push_back(static_cast<std::int32_t>(j));
  return out;
}

template <int Dim>
void check_against_brute_force(std::size_t n, double radius, double cell_factor, std::size_t n_query, unsigned seed) {
  Box<Dim> box;
  box.lo = Vec<Dim>::Constant(-0.2);
  box.hi = Vec<Dim>::Constant(0.8);
  box.hi[0] = 1.3;  // not a cube, so that a swapped axis would show
  const auto x = random_points<Dim>(n, box, 0.1, seed);
  isph::CellGrid<Dim> grid;
  grid.build(box, cell_factor * radius, x, x.size());
  isph::NeighbourList list;
  isph::build_neighbour_list(grid, x, n_query, radius, list);

  INFO("dimension " << Dim << ", " << n << " points, radius " << radius << ", cell size " << cell_factor
                    << " x radius, " << n_query << " queries");
  REQUIRE(list.n_rows() == n_query);
  const auto expected = brute_force_neighbours<Dim>(x, n_query, radius);
  std::size_t mismatches = 0, total = 0;
  for (std::size_t i = 0; i < n_query; ++i) {
    std::vector<std::int32_t> found(list.index.begin() + list.begin(i), list.index.begin() + list.end(i));
    std::sort(found.begin(), found.end());
    total += found.size();
    if (found != expected[i]) {
      if (mismatches < 5) {
        UNSCOPED_INFO("particle " << i << " at (" << x[i].transpose() << "): " << found.size() << " found, "
                                  << expected[i].size() << " expected");
      }
      ++mismatches;
    }
  }
  CHECK(mismatches == 0);
  // The test is only meaningful if particles actually have neighbours (a few tens on average here).
  CHECK(static_cast<double>(total) / static_cast<double>(n_query) > 5.0);

  // The grid's sorted order is a permutation grouping particles by cell, as Particles::permute relies on.
  std::vector<std::int32_t> sorted = grid.sorted();
  REQUIRE(sorted.size() == x.size());
  for (std::int64_t c = 0; c < grid.n_cells(); ++c)
    for (std::int64_t s = grid.cell_start(c); s < grid.cell_start(c + 1); ++s)
      REQUIRE(grid.cell_index(grid.cell_coords(x[sorted[s]])) == c);
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == static_cast<std::int32_t>(k));
}

isph::Case case_from_text(const std::string& text) { return isph::read_case_text(text, "test.yaml"); }

/// Check every owned particle's neighbour list against a brute-force minimum-image search over the owned
/// particles: the same source particles (by id), at the same distances. The periods exceed twice the support, so
/// a pair has at most one image within it.
template <int Dim>
void check_periodic_neighbours(isph::ParticleSystem<Dim>& s) {
  const auto& p = s.particles;
  const std::size_t n = s.n_owned();
  const double radius = s.kernel.support_radius();
  const Vec<Dim> period = s.domain.extent();
  for (int d = 0; d < Dim; ++d)
    if (s.periodic[d]) REQUIRE(period[d] > 2.0 * radius);

  // Owned particles were wrapped into [lo, hi) along periodic axes.
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d)
      if (s.periodic[d]) {
        REQUIRE(p.position[i][d] >= s.domain.lo[d]);
        REQUIRE(p.position[i][d] < s.domain.hi[d]);
      }

  // Each ghost is its source shifted by whole periods along periodic axes only, with the source's id.
  REQUIRE(s.halo().n_ghost() == p.n_ghost());
  REQUIRE(p.n_ghost() > 0);
  for (std::size_t g = n; g < p.size(); ++g) {
    const std::int32_t src = s.halo().source()[g - n];
    REQUIRE(src >= 0);
    REQUIRE(static_cast<std::size_t>(src) < n);
    CHECK(p.id[g] == p.id[src]);
    int shifted_axes = 0;
    for (int d = 0; d < Dim; ++d) {
      const double shift = p.position[g][d] - p.position[src][d];
      if (s.periodic[d]) {
        const double periods = shift / period[d];
        CHECK(std::abs(periods - std::round(periods)) < 1e-12);
        shifted_axes += std::round(periods) != 0.0;
      } else {
        CHECK(shift == 0.0);
      }
    }
    CHECK(shifted_axes >= 1);
  }

  std::size_t mismatches = 0, across_faces = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::pair<std::int64_t, double>> expected, found;
    for (std::size_t j = 0; j < n; ++j) {
      Vec<Dim> r = p.position[i] - p.position[j];
      for (int d = 0; d < Dim; ++d)
        if (s.periodic[d]) r[d] -= period[d] * std::round(r[d] / period[d]);
      if (j != i && r.norm() < radius) expected.emplace_back(p.id[j], r.norm());
    }
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const std::size_t src = static_cast<std::size_t>(j) < n ? j : s.halo().source()[j - n];
      found.emplace_back(p.id[src], (p.position[i] - p.position[j]).norm());
      across_faces += static_cast<std::size_t>(j) >= n;
    }
    std::sort(expected.begin(), expected.end());
    std::sort(found.begin(), found.end());
    bool same = expected.size() == found.size();
    // Distances to rounding: the ghost position carries one rounding of x + period.
    for (std::size_t k = 0; same && k < expected.size(); ++k)
      same = expected[k].first == found[k].first && std::abs(expected[k].second - found[k].second) < 1e-12;
    if (!same) {
      if (mismatches < 5)
        UNSCOPED_INFO("particle id " << p.id[i] << " at (" << p.position[i].transpose() << "): " << found.size()
                                     << " neighbours found, " << expected.size() << " expected");
      ++mismatches;
    }
  }
  CHECK(mismatches == 0);
  CHECK(across_faces > 0);
}

/// Move owned particles randomly by up to `amplitude` in each component, and push a few of them across the
/// periodic faces (by up to one period), so that the wrapping in Halo::build is exercised too.
template <int Dim>
void scramble(isph::ParticleSystem<Dim>& s, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto& p = s.particles;
  const Vec<Dim> period = s.domain.extent();
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    for (int d = 0; d < Dim; ++d) p.position[i][d] += amplitude * unit(rng);
    if (i % 17 == 0)
      for (int d = 0; d < Dim; ++d)
        if (s.periodic[d]) p.position[i][d] += (i % 2 ? 1.0 : -1.0) * period[d];
  }
}

}  // namespace

TEST_CASE("neighbour list equals a brute-force search on random points in 2D", "[neighbours]") {
  check_against_brute_force<2>(3000, 0.05, 1.0, 3000, 1);
  // Cells wider than the radius, and queries for only part of the particles (as for owned vs ghost particles).
  check_against_brute_force<2>(3000, 0.05, 1.7, 1000, 2);
  // A radius larger than the whole box: everything lands in one cell per axis (n_cells clamps to >= 1).
  check_against_brute_force<2>(500, 2.0, 1.0, 500, 3);
}

TEST_CASE("neighbour list equals a brute-force search on random points in 3D", "[neighbours]") {
  check_against_brute_force<3>(3000, 0.12, 1.0, 3000, 4);
  check_against_brute_force<3>(3000, 0.12, 1.4, 1500, 5);
}

TEST_CASE("positions outside the grid box and non-finite ones are clamped into boundary cells", "[neighbours]") {
  Box<2> box;
  box.hi = Vec<2>(1.0, 1.0);
  isph::CellGrid<2> grid;
  const std::vector<Vec<2>> x = {Vec<2>(-5.0, 0.5), Vec<2>(0.05, 0.5), Vec<2>(1e300, -1e300),
                                 Vec<2>(std::nan(""), 0.5)};
  grid.build(box, 0.1, x, x.size());
  const auto far_left = grid.cell_coords(x[0]);
  CHECK(far_left[0] == 0);
  CHECK(far_left[1] == 5);
  const auto far_corner = grid.cell_coords(x[2]);
  CHECK(far_corner[0] == grid.cell_coords(Vec<2>(1.0, 0.0))[0]);
  CHECK(far_corner[1] == 0);
  CHECK(grid.cell_coords(x[3])[0] == 0);
  // The clamped far-away point shares a cell with x[1] but is not its neighbour: distances are always checked.
  isph::NeighbourList list;
  isph::build_neighbour_list(grid, x, 2, 0.1, list);
  CHECK(list.count(0) == 0);
  CHECK(list.count(1) == 0);
}

TEST_CASE("periodic ghosts give a 2D particle the images of particles at the opposite face", "[neighbours][halo]") {
  auto c = case_from_text(R"(
name: periodic2d
dimension: 2
particle_spacing: 0.02
time: {end: 1.0}
domain: {min: [0, 0], max: [1, 0.5]}
periodic: [true, false]
geometry:
  - {type: fluid_box, min: [0, 0], max: [1, 0.3]}
)");
  isph::ParticleSystem<2> s(c, isph::build_scene<2>(c));
  s.update_neighbours(0);
  check_periodic_neighbours(s);

  // The particle nearest the middle of the left face sees, across x = 0, particles just inside x = 1: images at
  // x - 1, at the distance of the wrapped (minimum-image) separation.
  const auto& p = s.particles;
  std::size_t left = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (p.position[i][0] < 0.015 && std::abs(p.position[i][1] - 0.15) < 0.015) left = i;
  REQUIRE(p.position[left][0] < 0.015);
  int images = 0;
  for (auto k = s.neighbours().begin(left); k < s.neighbours().end(left); ++k) {
    const std::size_t j = s.neighbours().index[k];
    if (j < s.n_owned()) continue;
    const std::size_t src = s.halo().source()[j - s.n_owned()];
    CHECK(p.position[src][0] > 1.0 - s.kernel.support_radius());
    CHECK(p.position[j][0] == Approx(p.position[src][0] - 1.0).margin(1e-14));
    CHECK(p.position[j][1] == p.position[src][1]);
    ++images;
  }
  // With h = 1.3 dx the support radius is 2.6 dx. The particle at x = dx/2 sees the image column at x = -dx/2
  // (distance dx) with vertical offsets k dx, sqrt(1 + k^2) < 2.6: k = -2..2, 5 particles; and the one at
  // x = -3dx/2 with sqrt(4 + k^2) < 2.6: k = -1..1, 3 particles. 8 in all (the lattice is not perturbed yet).
  CHECK(images == 8);

  // After random displacements and particles pushed across the faces, the search is still exact.
  scramble(s, 0.3 * s.dx, 7);
  s.update_neighbours(1);
  check_periodic_neighbours(s);
}

TEST_CASE("periodic ghosts in 3D include edge images across two periodic axes", "[neighbours][halo]") {
  auto c = case_from_text(R"(
name: periodic3d
dimension: 3
particle_spacing: 0.04
time: {end: 1.0}
domain: {min: [0, 0, 0], max: [0.4, 0.44, 0.3]}
periodic: [true, true, false]
geometry:
  - {type: fluid_box, min: [0, 0, 0], max: [0.4, 0.44, 0.2]}
)");
  isph::ParticleSystem<3> s(c, isph::build_scene<3>(c));
  s.update_neighbours(0);
  check_periodic_neighbours(s);
  // The particle in the corner column (x, y near 0) has an image of the opposite corner column (x, y near the
  // upper faces), shifted by both periods.
  const auto& p = s.particles;
  bool corner_image = false;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (!(p.position[i][0] < 0.03 && p.position[i][1] < 0.03)) continue;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::size_t j = s.neighbours().index[k];
      if (j < s.n_owned()) continue;
      const Vec<3> shift = p.position[j] - p.position[s.halo().source()[j - s.n_owned()]];
      corner_image |= std::abs(shift[0] + 0.4) < 1e-12 && std::abs(shift[1] + 0.44) < 1e-12;
    }
  }
  CHECK(corner_image);

  scramble(s, 0.3 * s.dx, 11);
  s.update_neighbours(1);
  check_periodic_neighbours(s);
}
