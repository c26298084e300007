// The ISPH step stage by stage (solvers/isph_scheme.hpp), driven one stage at a time on still water in an open
// tank: the predictor gives u* = dt g everywhere (no viscous stress at rest), the projection removes it exactly
// (u^{n+1} = 0 up to the corners' error), and the pressure it leaves is hydrostatic with p = 0 on the free surface
// half a spacing above the top row: rho0 |g| dx (k + 1/2) on row k below it, book eqs. (1-2), (1-6)-(1-10), (1-3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "boundary/wall_contact.hpp"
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

TEST_CASE("wall contact: a wall thinner than a support pushes fluid back through the near face only",
          "[isph][wall_contact]") {
  // A wall_box two particles thick (faces x = 0 and x = 0.02): its back column (x = 0.005) has normals -x, and a
  // fluid particle just in front of the front face is within a support (2.6 dx) of it. Before the depth limit of
  // boundary/wall_contact.hpp the back column's "depth" (0.0205 m for particle a) was the largest, and the contact
  // moved the particle onto the back face, through the wall: the obstacle of cases/dam_break_3d.yaml at dx = 0.04.
  const char* const thin_wall = R"(
name: thin_wall
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
domain: {min: [-0.1, -0.1], max: [0.3, 0.3]}
neighbours: {reorder_interval: 0}  # keep the indices a and b below
geometry:
  - {type: wall_box, min: [0, 0], max: [0.02, 0.2]}
  - {type: fluid_box, min: [0.1, 0.0], max: [0.12, 0.02]}
)";
  const isph::Case c = isph::read_case_text(thin_wall, "thin_wall.yaml");
  isph::ParticleSystem<2> s(c, isph::build_scene<2>(c));
  auto& p = s.particles;
  std::vector<std::size_t> fluid;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (isph::is_fluid(p.kind[i])) fluid.push_back(i);
  REQUIRE(fluid.size() == 4);
  // a: 0.05 dx in front of the front face (no contact); b: 0.1 dx behind it (pushed back onto it). The other two
  // stay far away.
  const std::size_t a = fluid[0], b = fluid[1];
  p.position[a] = isph::Vec<2>(0.0205, 0.1);
  p.position[b] = isph::Vec<2>(0.019, 0.15);
  p.velocity[a] = p.velocity[b] = isph::Vec<2>(-1.0, 0.0);
  s.update_neighbours(0);
  isph::WallMotion<2> motion;
  isph::wall_motion(s, 0.0, motion);
  CHECK(isph::enforce_wall_contact(s, motion) == 1);
  CHECK(p.position[a][0] == Approx(0.0205));
  CHECK(p.velocity[a][0] == Approx(-1.0));
  // b goes back onto the front face x = 0.02 (dx/2 in front of the front column), its velocity into the wall removed.
  CHECK(p.position[b][0] == Approx(0.02));
  CHECK(p.position[b][1] == Approx(0.15));
  CHECK(p.velocity[b][0] == Approx(0.0).margin(1e-15));
}

TEST_CASE("the drift-kick-drift step is exact for free fall, whatever the sequence of step lengths",
          "[isph][time_step]") {
  // A 2 x 5 block with no walls: every particle is a surface particle, the pressure stays 0 and each particle falls
  // freely. The midpoint step moves it by dt (u^n + u^{n+1}) / 2, exact for a constant acceleration: after any
  // sequence of steps r = r0 + g t^2 / 2 to round-off. A first-order position update r += dt u^{n+1} (the earlier
  // symplectic Euler) ends g sum(dt^2) / 2 = 1.86e-4 m low here (measured), 1e6 times the bound below.
  const char* const block = R"(
name: free_fall
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
domain: {min: [-1, -1], max: [1, 1]}
shifting: {enabled: false}  # shifting moves a block's surface particles: not the integrator under test
geometry:
  - {type: fluid_box, min: [0, 0], max: [0.02, 0.05]}
)";
  const isph::Case c = isph::read_case_text(block, "free_fall.yaml");
  isph::ParticleSystem<2> s(c, isph::build_scene<2>(c));
  s.update_neighbours(0);
  isph::StageLog log;
  isph::IsphScheme<2> scheme(c, s, log);
  auto& p = s.particles;
  REQUIRE(s.n_owned() == 10);
  // In free fall the pressure and its gradient vanish (the generator starts fluid hydrostatic, which a falling
  // block is not); the surface particles' Dirichlet value, (dx/2) |grad p|, then stays 0.
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    p.pressure[i] = 0.0;
    p.pressure_gradient[i].setZero();
  }
  std::map<std::int64_t, isph::Vec<2>> start;
  for (std::size_t i = 0; i < s.n_owned(); ++i) start[p.id[i]] = p.position[i];

  double t = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double dt = (k % 3 == 0) ? 1.5e-3 : 0.5e-3;  // unequal steps: a half-step offset would not cancel
    const isph::StepReport r = scheme.step(t, dt, k + 1);
    REQUIRE(r.n_surface == 10);
    t += dt;
  }
  const isph::Vec<2> g = s.gravity;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const isph::Vec<2> exact = start[p.id[i]] + 0.5 * t * t * g;
    CHECK((p.position[i] - exact).norm() < 1e-10);
    CHECK((p.velocity[i] - t * g).norm() < 1e-12);
    CHECK(std::abs(p.pressure[i]) < 1e-9);
  }
}
