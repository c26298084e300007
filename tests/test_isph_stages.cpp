// The ISPH step stage by stage (solvers/isph_scheme.hpp), driven one stage at a time on still water in an open
// tank: the predictor gives u* = dt g everywhere (no viscous stress at rest), the projection removes it exactly
// (u^{n+1} = 0 up to the corners' error), and the pressure it leaves is hydrostatic with p = 0 on the free surface
// half a spacing above the top row: rho0 |g| dx (k + 1/2) on row k below it, book eqs. (1-2), (1-6)-(1-10), (1-3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "case/case.hpp"
#include "core/stage_log.hpp"
#include "geometry/scene.hpp"
#include "solvers/isph_scheme.hpp"
#include "system/particle_system.hpp"

namespace {

const char* const still_water = R"(
name: stages
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
pressure_solver: {rtol: 1.0e-12}
geometry:
  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}
)";

}  // namespace

TEST_CASE("ISPH stages on still water: u* = dt g, the projection restores rest, the pressure is hydrostatic",
          "[isph][stages]") {
  const isph::Case c = isph::read_case_text(still_water, "stages.yaml");
  isph::ParticleSystem<2> s(c, isph::build_scene<2>(c));
  s.update_neighbours(0);
  isph::StageLog log;
  isph::IsphScheme<2> scheme(c, s, log);
  const double dt = 1e-3, g = 9.81, rho0 = c.fluid.density, dx = c.particle_spacing;
  const auto& p = s.particles;

  REQUIRE(scheme.detect_free_surface() > 0);
  scheme.predict(0.0, dt);
  // At rest the viscous term vanishes identically (u^n = 0 and the no-slip wall velocity is 0), so
  // u* = dt g to round-off.
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    CHECK(std::abs(scheme.u_star()[i][0]) < 1e-15);
    CHECK(std::abs(scheme.u_star()[i][1] + dt * g) < 1e-15);
  }
  scheme.assemble_ppe(dt);
  const isph::PpeSolveResult solved = scheme.solve_ppe(1);
  CHECK(solved.reason > 0);
  scheme.correct(dt);

  // The projection must take all of dt g back. It does exactly (to the solver's rtol 1e-12) except where the
  // surface meets a side wall: the wall particles above the water tilt the outward normal of the two corner surface
  // particles, which then carry rho0 g dx/2 (g . n) = 47.2 Pa instead of 49.05 Pa (measured), and the 4% error
  // leaves them |u| = 8.6e-5 m/s after this step of 1e-3 s (measured). 2e-4 m/s bounds that; a missing wall or
  // surface term leaves O(dt g) = 1e-2 m/s.
  double u_max = 0.0;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (isph::is_fluid(p.kind[i])) u_max = std::max(u_max, p.velocity[i].norm());
  CHECK(u_max < 2e-4);

  // Pressure by row: rho0 g dx / 2 on the surface row (surface_offset 0.5) and rho0 g dx more on each row below.
  // The consistency term of ppe_assembly.hpp makes the operator exact for the linear hydrostatic pressure; what
  // remains is the corners' error above spread through the solve: 0.16 Pa at most (measured, 1.6e-3 of a row
  // step). The bound 5e-3 of the row step is far below the error of p = 0 on the centres (half a row step).
  std::map<long, std::pair<double, int>> rows;  // row index from the top -> (sum of p, count)
  double top = -1e300;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (isph::is_fluid(p.kind[i])) top = std::max(top, p.position[i][1]);
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (!isph::is_fluid(p.kind[i])) continue;
    const double x = p.position[i][0];
    if (x < 3 * dx || x > 0.3 - 3 * dx) continue;  // away from the side walls
    auto& row = rows[std::lround((top - p.position[i][1]) / dx)];
    row.first += p.pressure[i];
    row.second += 1;
  }
  REQUIRE(rows.size() == 20);
  for (const auto& [k, row] : rows) {
    INFO("row " << k << " below the surface");
    CHECK(std::abs(row.first / row.second - rho0 * g * dx * (k + 0.5)) < 5e-3 * rho0 * g * dx);
  }
}
