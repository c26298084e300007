// The ISPH step stage by stage (solvers/isph_scheme.hpp), driven one stage at a time on still water in an open
// tank: the predictor gives u* = dt g everywhere (no viscous stress at rest), the projection removes it exactly
// (u^{n+1} = 0 to the solver tolerance), and the pressure it leaves is hydrostatic: zero on the surface row, and
// growing by rho0 |g| dx per row below it, book eqs. (1-2), (1-6)-(1-10), (1-3).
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

  // The projection must take all of dt g back: what remains is the solver's error, a relative 1e-12 of the
  // pressure (rtol), i.e. |u| ~ dt/rho0 * 1e-12 * rho0 g H / dx, far below 1e-9 m/s.
  double u_max = 0.0;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (isph::is_fluid(p.kind[i])) u_max = std::max(u_max, p.velocity[i].norm());
  CHECK(u_max < 1e-9);

  // Pressure by row: zero on the surface row, and rho0 g dx more on each row below. The rows away from the
  // bottom corner rows (whose supports hold walls on two sides) must meet it to 1e-6 of the row step: the
  // consistency term of ppe_assembly.hpp makes the discrete operator exact for a linear pressure.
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
  CHECK(std::abs(rows[0].first / rows[0].second) < 1e-9);
  for (const auto& [k, row] : rows) {
    INFO("row " << k << " below the surface");
    CHECK(std::abs(row.first / row.second - rho0 * g * dx * k) < 1e-6 * rho0 * g * dx);
  }
}
