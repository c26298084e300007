// Free-surface detection (src/free_surface/free_surface.hpp) on still water: a rectangular block in empty space,
// whose six (four) sides are all free, and a block resting in an open tank, whose only free side is the top.
// Also the measured divergence of position div(r) of the outermost and second particle rows with the default kernel
// (Wendland C2, h/dx = 1.3), which the default thresholds (1.5 in 2D, 2.4 in 3D) must separate.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "free_surface/free_surface.hpp"
#include "geometry/scene.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::ParticleSystem;
using isph::Vec;

template <int Dim>
ParticleSystem<Dim> make_system(const isph::Case& c) {
  ParticleSystem<Dim> s(c, isph::build_scene<Dim>(c));
  s.update_neighbours(0);
  return s;
}

isph::Case::FreeSurface parameters_of(const isph::Case& c, bool scan) {
  isph::Case::FreeSurface p = c.free_surface;
  p.scan = scan;
  return p;
}

/// The fluid particles within dx/2 of a given lattice row: coordinate `axis` equal to `value` up to dx/4.
template <int Dim>
bool on_row(const ParticleSystem<Dim>& s, std::size_t i, int axis, double value) {
  return std::abs(s.particles.position[i][axis] - value) < 0.25 * s.dx;
}

struct Range {
  double lo = 1e300, hi = -1e300;
  int n = 0;
  void add(double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    ++n;
  }
};

struct FlagComparison {
  int n_expected = 0;
  int wrongly_flagged = 0;  ///< flagged but not expected
  int missed = 0;           ///< expected but not flagged
  std::string examples;     ///< the first few mismatches, for the failure message
};

/// Compare the flags of the fluid particles with `expected(i)`. Wall particles must never be flagged.
template <int Dim, class Expected>
FlagComparison compare_flags(const ParticleSystem<Dim>& s, const isph::FreeSurfaceFields<Dim>& fields,
                             Expected&& expected) {
  FlagComparison out;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const bool got = s.particles.free_surface[i] != 0;
    if (!isph::is_fluid(s.particles.kind[i])) {
      out.wrongly_flagged += got;
      continue;
    }
    const bool want = expected(i);
    out.n_expected += want;
    if (want != got) {
      if (out.wrongly_flagged + out.missed < 8) {
        std::ostringstream line;
        line << (got ? "flagged" : "missed") << " particle at (" << s.particles.position[i].transpose()
             << "), div(r) = " << fields.div_r[i] << "\n";
        out.examples += line.str();
      }
      (got ? out.wrongly_flagged : out.missed)++;
    }
  }
  return out;
}

template <int Dim, class Expected>
void check_flags(const ParticleSystem<Dim>& s, const isph::FreeSurfaceFields<Dim>& fields, Expected&& expected) {
  const FlagComparison r = compare_flags(s, fields, expected);
  INFO(r.examples);
  CHECK(r.n_expected > 0);
  CHECK(r.wrongly_flagged == 0);
  CHECK(r.missed == 0);
}

/// A block [0, L]^Dim in empty space: the outer layer of every side is the surface.
template <int Dim>
void check_free_block(double length, double dx, bool scan) {
  const std::string dim = std::to_string(Dim);
  const std::string l = std::to_string(length);  // 0.3 and 0.24: exact in six decimals
  const std::string box =
      Dim == 2 ? "min: [0, 0], max: [" + l + ", " + l + "]" : "min: [0, 0, 0], max: [" + l + ", " + l + ", " + l + "]";
  const isph::Case c =
      isph::read_case_text("name: block\ndimension: " + dim + "\nparticle_spacing: " + std::to_string(dx) +
                               "\ntime: {end: 1.0}\ngeometry:\n  - {type: "
                               "fluid_box, " +
                               box + "}\n",
                           "block.yaml");
  auto s = make_system<Dim>(c);
  isph::FreeSurfaceFields<Dim> fields;
  const auto n_flagged = isph::detect_free_surface(s, parameters_of(c, scan), fields);
  INFO("dimension " << Dim << ", free block, umbrella scan " << (scan ? "on" : "off"));
  const double first = 0.5 * dx, last = length - 0.5 * dx;
  auto outer = [&](std::size_t i) {
    for (int d = 0; d < Dim; ++d)
      if (on_row(s, i, d, first) || on_row(s, i, d, last)) return true;
    return false;
  };
  check_flags(s, fields, outer);
  std::int64_t n_outer = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i) n_outer += outer(i);
  CHECK(n_flagged == n_outer);

  // div(r) of the top face (outer row) and the row below it, away from the edges of the face (more than one
  // support radius from the other sides, so that the support is cut by the top face only), and deep inside.
  const double radius = s.kernel.support_radius();
  Range top, second, inside;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const Vec<Dim>& x = s.particles.position[i];
    bool away_from_sides = true;
    for (int d = 0; d < Dim - 1; ++d) away_from_sides &= x[d] > radius && x[d] < length - radius;
    if (!away_from_sides) continue;
    if (on_row(s, i, Dim - 1, last)) top.add(fields.div_r[i]);
    if (on_row(s, i, Dim - 1, last - dx)) second.add(fields.div_r[i]);
    if (x[Dim - 1] > radius && x[Dim - 1] < length - radius) inside.add(fields.div_r[i]);
  }
  REQUIRE(top.n > 0);
  REQUIRE(second.n > 0);
  REQUIRE(inside.n > 0);
  if (scan)
    std::printf(
        "dimension %d, free block, Wendland C2, h/dx = %.1f: div(r) outer row %.4f..%.4f, second row "
        "%.4f..%.4f, interior %.4f..%.4f; threshold %.2f\n",
        Dim, c.kernel.h_over_dx, top.lo, top.hi, second.lo, second.hi, inside.lo, inside.hi, c.free_surface.threshold);
  // The default threshold must separate the rows (that is how it was chosen, see case_reader.cpp).
  CHECK(top.hi < c.free_surface.threshold);
  CHECK(second.lo > c.free_surface.threshold);
  // Every outer-row particle of a flat face sees the same half-lattice, every second-row one the same
  // three-quarter lattice: one value per row, up to rounding (~1e-14 for sums of O(1) terms; bound 1e-10).
  CHECK(top.hi - top.lo < 1e-10);
  CHECK(second.hi - second.lo < 1e-10);
  // Deep inside div(r) is Dim times the lattice moment m (0.974 in 2D, 0.979 in 3D, test_operators.cpp): within
  // 3% of Dim.
  CHECK(inside.lo == Approx(Dim).epsilon(0.03));
  CHECK(inside.hi == Approx(Dim).epsilon(0.03));
}

/// Stage 2 alone: with the div(r) test switched off (threshold 0) and every particle with a cut support made a
/// candidate (candidate_eigenvalue 1: lambda_min(M_i) is 0.974 (2D) / 0.979 (3D) even in full support, and below
/// that wherever the support is cut), the umbrella scan must still flag exactly the outer layer: the particles
/// below it find the outer layer in their umbrella, the outer ones find nothing above them.
template <int Dim>
void check_umbrella_scan_alone(const std::string& case_text,
                               const std::function<bool(const ParticleSystem<Dim>&, std::size_t)>& expected) {
  const isph::Case c = isph::read_case_text(case_text, "scan.yaml");
  auto s = make_system<Dim>(c);
  isph::Case::FreeSurface parameters;
  parameters.threshold = 0.0;
  parameters.scan = true;
  isph::FreeSurfaceFields<Dim> fields;
  isph::detect_free_surface(s, parameters, fields, /*candidate_eigenvalue=*/1.0);
  INFO("dimension " << Dim << ", umbrella scan alone");
  check_flags(s, fields, [&](std::size_t i) { return expected(s, i); });
}

/// A block resting in an open tank that it fills to `depth`: only the top row is surface, not the rows along the
/// walls and the floor.
template <int Dim>
void check_block_in_open_tank(const std::string& case_text, double top_row, bool scan) {
  const isph::Case c = isph::read_case_text(case_text, "tank.yaml");
  auto s = make_system<Dim>(c);
  isph::FreeSurfaceFields<Dim> fields;
  isph::detect_free_surface(s, parameters_of(c, scan), fields);
  INFO("dimension " << Dim << ", open tank, umbrella scan " << (scan ? "on" : "off"));
  const auto top = [&](std::size_t i) { return on_row(s, i, Dim - 1, top_row); };
  if (scan) {
    check_flags(s, fields, top);
  } else {
    // Without the umbrella scan, div(r) alone misses top-row particles whose support the walls rising above the
    // water fill (in 3D the corner columns, with walls on two sides): exactly what the scan is for
    // (free_surface.hpp). Still, nothing below the top row may be flagged.
    const FlagComparison r = compare_flags(s, fields, top);
    INFO(r.examples);
    CHECK(r.wrongly_flagged == 0);
    CHECK(r.missed < r.n_expected / 4);
  }
  // Along the walls the support is cut by the wall face but the wall particles fill it: div(r) stays near Dim,
  // far above the threshold, for every fluid particle below the top two rows.
  Range walls_side;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (isph::is_fluid(s.particles.kind[i]) && s.particles.position[i][Dim - 1] < top_row - 1.5 * s.dx)
      walls_side.add(fields.div_r[i]);
  if (scan)
    std::printf("dimension %d, open tank: div(r) of fluid below the top two rows %.4f..%.4f\n", Dim, walls_side.lo,
                walls_side.hi);
  CHECK(walls_side.lo > c.free_surface.threshold);
}

}  // namespace

TEST_CASE("free surface of a still 2D block in empty space is exactly its outer layer", "[free_surface]") {
  check_free_block<2>(0.3, 0.01, true);
  check_free_block<2>(0.3, 0.01, false);
}

TEST_CASE("free surface of a still 3D block in empty space is exactly its outer layer", "[free_surface]") {
  check_free_block<3>(0.24, 0.02, true);
  check_free_block<3>(0.24, 0.02, false);
}

TEST_CASE("free surface of still water in an open 2D tank is the top row only", "[free_surface]") {
  const std::string text = R"(
name: tank2d
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}
)";
  check_block_in_open_tank<2>(text, 0.195, true);
  check_block_in_open_tank<2>(text, 0.195, false);
}

TEST_CASE("free surface of still water in an open 3D tank is the top layer only", "[free_surface]") {
  const std::string text = R"(
name: tank3d
dimension: 3
particle_spacing: 0.02
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0, 0], max: [0.2, 0.2, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0, 0], max: [0.2, 0.2, 0.16]}
)";
  check_block_in_open_tank<3>(text, 0.15, true);
  check_block_in_open_tank<3>(text, 0.15, false);
}

TEST_CASE("the umbrella scan alone flags exactly the outer layer of still water", "[free_surface]") {
  check_umbrella_scan_alone<2>(R"(
name: block2d
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
geometry:
  - {type: fluid_box, min: [0, 0], max: [0.2, 0.1]}
)",
                               [](const ParticleSystem<2>& s, std::size_t i) {
                                 const Vec<2>& x = s.particles.position[i];
                                 return x[0] < 0.01 || x[0] > 0.19 || x[1] < 0.01 || x[1] > 0.09;
                               });
  check_umbrella_scan_alone<2>(
      R"(
name: tank2d
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}
)",
      [](const ParticleSystem<2>& s, std::size_t i) { return s.particles.position[i][1] > 0.19; });
  check_umbrella_scan_alone<3>(
      R"(
name: tank3d
dimension: 3
particle_spacing: 0.02
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0, 0], max: [0.2, 0.2, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0, 0], max: [0.2, 0.2, 0.16]}
)",
      [](const ParticleSystem<3>& s, std::size_t i) { return s.particles.position[i][2] > 0.14; });
}
