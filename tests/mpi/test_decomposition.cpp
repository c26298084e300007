// Domain decomposition over MPI ranks (src/decomposition/, src/neighbours/halo.hpp), run under mpirun with 1, 2 and
// 4 ranks (tests/mpi/CMakeLists.txt): the Hilbert curve, the distributed neighbour search against a brute-force
// search over all particles of all ranks, ghosts carrying their sources' fields, and migration and rebalancing
// conserving particles. In the style of Cabana's MPI tests: every rank checks its own particles, collectives are
// called unconditionally so that a failed check on one rank cannot leave the others waiting.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "case/case.hpp"
#include "decomposition/decomposition.hpp"
#include "decomposition/space_filling_curve.hpp"
#include "geometry/scene.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::Vec;

/// What every rank knows of every particle: gathered owned particles of all ranks, by id.
template <int Dim>
struct GlobalParticle {
  std::int64_t id;
  Vec<Dim> position;
  Vec<Dim> velocity;
  double mass;
  std::int32_t kind;
  int rank;
};

template <int Dim>
std::vector<GlobalParticle<Dim>> gather(const isph::ParticleSystem<Dim>& s) {
  const auto& p = s.particles;
  std::vector<GlobalParticle<Dim>> local;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    local.push_back({p.id[i], p.position[i], p.velocity[i], p.mass[i], p.kind[i], s.comm.rank()});
  return s.comm.all_gather(local);
}

/// The owned particles of all ranks are exactly ids 0..n-1, each on one rank.
template <int Dim>
void check_conserved(const isph::ParticleSystem<Dim>& s, std::int64_t n_expected, double mass_expected) {
  const auto all = gather(s);
  CHECK(static_cast<std::int64_t>(all.size()) == n_expected);
  std::vector<std::int64_t> ids;
  double mass = 0.0;
  for (const auto& g : all) {
    ids.push_back(g.id);
    mass += g.mass;
  }
  std::sort(ids.begin(), ids.end());
  bool complete = ids.size() == static_cast<std::size_t>(n_expected);
  for (std::size_t k = 0; complete && k < ids.size(); ++k) complete = ids[k] == static_cast<std::int64_t>(k);
  CHECK(complete);
  // The masses are summed in a different order on every check: equal to round-off of the sum.
  CHECK(mass == Approx(mass_expected).epsilon(1e-12));
}

/// Every owned particle's neighbours (source id, distance) against a brute-force minimum-image search over all
/// particles of all ranks; every ghost carries its source's fields and sits at its source's position plus whole
/// periods. Returns the number of neighbour pairs that cross a rank boundary (ghosts from other ranks).
template <int Dim>
std::int64_t check_neighbours(const isph::ParticleSystem<Dim>& s) {
  const auto& p = s.particles;
  const std::size_t n = s.n_owned();
  const double radius = s.kernel.support_radius();
  const Vec<Dim> period = s.domain.extent();
  const auto all = gather(s);
  std::map<std::int64_t, std::size_t> by_id;
  for (std::size_t k = 0; k < all.size(); ++k) by_id[all[k].id] = k;

  std::size_t bad_ghosts = 0;
  for (std::size_t g = n; g < p.size(); ++g) {
    const auto it = by_id.find(p.id[g]);
    if (it == by_id.end()) {
      ++bad_ghosts;
      continue;
    }
    const auto& src = all[it->second];
    bool ok = src.velocity == p.velocity[g] && src.mass == p.mass[g] && src.kind == p.kind[g];
    for (int d = 0; d < Dim; ++d) {
      const double shift = p.position[g][d] - src.position[d];
      if (s.periodic[d]) {
        const double periods = shift / period[d];
        ok &= std::abs(periods - std::round(periods)) < 1e-12;
      } else {
        ok &= shift == 0.0;
      }
    }
    // A ghost from another rank has no local source; a periodic image of an own particle names it.
    const std::int32_t local = s.halo().source()[g - n];
    ok &= (local >= 0) == (src.rank == s.comm.rank());
    bad_ghosts += !ok;
  }
  CHECK(bad_ghosts == 0);

  std::size_t mismatches = 0;
  std::int64_t remote_pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::pair<std::int64_t, double>> expected, found;
    for (const auto& q : all) {
      Vec<Dim> r = p.position[i] - q.position;
      for (int d = 0; d < Dim; ++d)
        if (s.periodic[d]) r[d] -= period[d] * std::round(r[d] / period[d]);
      if (q.id != p.id[i] && r.norm() < radius) expected.emplace_back(q.id, r.norm());
    }
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      found.emplace_back(p.id[j], (p.position[i] - p.position[j]).norm());
      remote_pairs += static_cast<std::size_t>(j) >= n && s.halo().source()[j - n] < 0;
    }
    std::sort(expected.begin(), expected.end());
    std::sort(found.begin(), found.end());
    bool same = expected.size() == found.size();
    // Distances to rounding: a periodic image carries one rounding of x + period.
    for (std::size_t k = 0; same && k < expected.size(); ++k)
      same = expected[k].first == found[k].first && std::abs(expected[k].second - found[k].second) < 1e-12;
    if (!same && mismatches++ < 5)
      UNSCOPED_INFO("rank " << s.comm.rank() << ": particle id " << p.id[i] << " at (" << p.position[i].transpose()
                            << "): " << found.size() << " neighbours found, " << expected.size() << " expected");
  }
  CHECK(mismatches == 0);
  return s.comm.sum(remote_pairs);
}

/// Random displacements of up to `amplitude` per component, the same on every rank for a given particle id (so
/// that the result does not depend on the partition), pushing a few particles across periodic faces.
template <int Dim>
void scramble(isph::ParticleSystem<Dim>& s, double amplitude, double drift, unsigned seed) {
  auto& p = s.particles;
  const Vec<Dim> period = s.domain.extent();
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    std::mt19937 rng(seed * 1000003u + static_cast<unsigned>(p.id[i]));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    if (isph::is_wall(p.kind[i])) continue;
    for (int d = 0; d < Dim; ++d) p.position[i][d] += amplitude * unit(rng);
    // A steady flow along the first axis: particles cross rank boundaries and periodic faces, stray between
    // migrations, and now and then stray far enough to force one.
    if (s.periodic[0]) p.position[i][0] += drift;
    if (p.id[i] % 17 == 0)
      for (int d = 0; d < Dim; ++d)
        if (s.periodic[d]) p.position[i][d] += (p.id[i] % 2 ? 1.0 : -1.0) * period[d];
  }
}

const char* const tank_2d = R"(
name: tank2d
dimension: 2
particle_spacing: 0.02
time: {end: 1.0}
neighbours: {reorder_interval: 5}
geometry:
  - {type: tank, min: [0, 0], max: [1.0, 0.6], open_top: true}
  - {type: fluid_box, min: [0, 0], max: [0.4, 0.4]}
)";

const char* const periodic_2d = R"(
name: periodic2d
dimension: 2
particle_spacing: 0.02
time: {end: 1.0}
neighbours: {reorder_interval: 5}
domain: {min: [0, -0.1], max: [0.5, 0.5]}
periodic: [true, false]
geometry:
  - {type: wall_box, min: [0, -0.06], max: [0.5, 0.0]}
  - {type: fluid_box, min: [0, 0], max: [0.5, 0.3]}
)";

const char* const periodic_3d = R"(
name: periodic3d
dimension: 3
particle_spacing: 0.04
time: {end: 1.0}
neighbours: {reorder_interval: 5}
domain: {min: [0, 0, 0], max: [0.4, 0.44, 0.3]}
periodic: [true, true, false]
geometry:
  - {type: fluid_box, min: [0, 0, 0], max: [0.4, 0.44, 0.2]}
)";

template <int Dim>
void check_case(const char* text, int steps) {
  const isph::Case c = isph::read_case_text(text, "test.yaml");
  isph::ParticleSystem<Dim> s(c, isph::build_scene<Dim>(c));
  const std::int64_t n_total = s.comm.sum(static_cast<std::int64_t>(s.n_owned()));
  double mass = 0.0;
  for (const auto& g : gather(s)) mass += g.mass;
  INFO(s.comm.size() << " ranks");
  std::int64_t remote = 0;
  for (int step = 0; step < steps; ++step) {
    // Steps 0, 5, 10, ... migrate (reorder_interval 5 below); in between particles stray.
    s.update_neighbours(step);
    check_conserved(s, n_total, mass);
    remote += check_neighbours(s);
    scramble(s, 0.4 * s.dx, 0.3 * s.decomposition().cell_size(0), static_cast<unsigned>(step + 1));
  }
  // On several ranks the test must have seen pairs across rank boundaries, and particles must have moved between
  // ranks.
  if (s.comm.size() > 1) {
    CHECK(remote > 0);
    CHECK(s.partition_stats().migrated > 0);
  }
}

}  // namespace

TEST_CASE("the Hilbert index is a bijection whose consecutive cells are face neighbours", "[decomposition]") {
  for (int bits = 1; bits <= 5; ++bits) {
    const std::uint64_t n = std::uint64_t{1} << (2 * bits);
    std::set<std::array<std::uint32_t, 2>> seen;
    std::array<std::uint32_t, 2> previous{};
    bool adjacent = true, inverse = true;
    for (std::uint64_t h = 0; h < n; ++h) {
      const auto c = isph::hilbert_cell<2>(h, bits);
      inverse &= isph::hilbert_index<2>(c, bits) == h;
      seen.insert(c);
      if (h > 0) {
        const int step = std::abs(static_cast<int>(c[0]) - static_cast<int>(previous[0])) +
                         std::abs(static_cast<int>(c[1]) - static_cast<int>(previous[1]));
        adjacent &= step == 1;
      }
      previous = c;
    }
    CHECK(seen.size() == n);
    CHECK(inverse);
    CHECK(adjacent);
  }
  for (int bits = 1; bits <= 3; ++bits) {
    const std::uint64_t n = std::uint64_t{1} << (3 * bits);
    std::set<std::array<std::uint32_t, 3>> seen;
    std::array<std::uint32_t, 3> previous{};
    bool adjacent = true, inverse = true;
    for (std::uint64_t h = 0; h < n; ++h) {
      const auto c = isph::hilbert_cell<3>(h, bits);
      inverse &= isph::hilbert_index<3>(c, bits) == h;
      seen.insert(c);
      if (h > 0) {
        int step = 0;
        for (int d = 0; d < 3; ++d) step += std::abs(static_cast<int>(c[d]) - static_cast<int>(previous[d]));
        adjacent &= step == 1;
      }
      previous = c;
    }
    CHECK(seen.size() == n);
    CHECK(inverse);
    CHECK(adjacent);
  }
}

TEST_CASE("distributed neighbours equal a brute-force search over all ranks, in a 2D tank", "[decomposition]") {
  check_case<2>(tank_2d, 12);
}

TEST_CASE("distributed neighbours across periodic faces and rank boundaries, 2D", "[decomposition]") {
  check_case<2>(periodic_2d, 12);
}

TEST_CASE("distributed neighbours across two periodic axes and rank boundaries, 3D", "[decomposition]") {
  check_case<3>(periodic_3d, 7);
}
