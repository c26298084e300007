// The pressure Poisson equation as assembled by solvers/ppe_assembly.hpp (book eqs. 1-6, 1-8, 1-9, 1-10), for
// still water in an open tank: structure of the matrix (symmetry, zero row sums, Dirichlet rows at the surface,
// M-matrix signs), the divergence source, and the hydrostatic pressure that solving it with PETSc
// (solvers/pressure_solver.hpp) must give.
#include <catch2/catch.hpp>

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "case/case.hpp"
#include "free_surface/free_surface.hpp"
#include "geometry/scene.hpp"
#include "operators/sph_operators.hpp"
#include "solvers/ppe_assembly.hpp"
#include "solvers/pressure_solver.hpp"
#include "system/particle_system.hpp"

namespace {

using isph::Mat;
using isph::ParticleSystem;
using isph::PpeSystem;
using isph::Vec;

const char* const tank_2d = R"(
name: ppe2d
dimension: 2
particle_spacing: 0.01
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}
)";

const char* const tank_3d = R"(
name: ppe3d
dimension: 3
particle_spacing: 0.01
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0, 0], max: [0.1, 0.1, 0.15], open_top: true}
  - {type: fluid_box, min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
)";

constexpr double dt = 1e-3;

/// A tank of still water with the free surface detected as the schemes do (case defaults: threshold and scan).
template <int Dim>
ParticleSystem<Dim> make_tank(const char* text) {
  const isph::Case c = isph::read_case_text(text, "tank.yaml");
  ParticleSystem<Dim> s(c, isph::build_scene<Dim>(c));
  s.update_neighbours(0);
  isph::FreeSurfaceFields<Dim> fields;
  isph::detect_free_surface(s, c.free_surface, fields);
  return s;
}

/// Walls: u* = v_w + dt g with v_w = 0 (as IsphScheme::predict). Fluid: dt g + A x with a non-symmetric A of
/// trace 3 (2D) / 4.5 (3D), so that the source -(rho0/dt) div(u*) is non-trivial.
template <int Dim>
Mat<Dim> velocity_gradient() {
  Mat<Dim> a = Mat<Dim>::Zero();
  a(0, 0) = 1.0;
  a(0, 1) = 0.5;
  a(1, 0) = -2.0;
  a(1, 1) = 2.0;
  if (Dim == 3) {
    a(2, 2) = 1.5;
    a(2, 0) = 0.3;
  }
  return a;
}

template <int Dim>
std::vector<Vec<Dim>> make_u_star(const ParticleSystem<Dim>& s, bool linear_part) {
  const Mat<Dim> a = velocity_gradient<Dim>();
  std::vector<Vec<Dim>> u(s.particles.size());
  for (std::size_t j = 0; j < u.size(); ++j) {
    u[j] = dt * s.gravity;
    if (linear_part && isph::is_fluid(s.particles.kind[j])) u[j] += a * s.particles.position[j];
  }
  return u;
}

template <int Dim>
PpeSystem assemble(const ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& u_star) {
  // Gw_i = rho0 (g - a_w) with resting walls: rho0 g for every particle.
  const std::vector<Vec<Dim>> wall_gradient(s.n_owned(), s.rho0 * s.gravity);
  PpeSystem sys;
  isph::number_ppe_rows(s, sys);
  isph::assemble_ppe(s, u_star, wall_gradient, dt, sys);
  return sys;
}

template <int Dim>
bool is_surface(const ParticleSystem<Dim>& s, std::size_t i) {
  return isph::is_fluid(s.particles.kind[i]) && s.particles.free_surface[i];
}

template <int Dim>
void check_matrix_structure(const char* text) {
  const auto s = make_tank<Dim>(text);
  const auto sys = assemble(s, make_u_star(s, true));
  const auto& p = s.particles;
  INFO("dimension " << Dim);

  // Numbering: one row per owned fluid particle, in particle order, none for walls.
  const std::size_t n_fluid = p.count_kind(isph::Kind::fluid);
  REQUIRE(sys.n_local == static_cast<PetscInt>(n_fluid));
  REQUIRE(sys.n_global == sys.n_local);  // one process
  REQUIRE(sys.row_start == 0);
  REQUIRE(sys.row_ptr.size() == n_fluid + 1);
  REQUIRE(sys.rhs.size() == n_fluid);
  for (PetscInt r = 0; r < sys.n_local; ++r) REQUIRE(sys.row_of[sys.particle[r]] == r);
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (isph::is_wall(p.kind[i])) REQUIRE(sys.row_of[i] == -1);

  std::map<std::pair<PetscInt, PetscInt>, double> entry;
  for (PetscInt r = 0; r < sys.n_local; ++r)
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) {
      REQUIRE(sys.col[k] >= 0);
      REQUIRE(sys.col[k] < sys.n_global);
      // No column twice in a row (no periodic images here).
      REQUIRE(entry.emplace(std::make_pair(r, sys.col[k]), sys.val[k]).second);
    }

  int n_surface = 0, n_plain = 0, n_next_to_surface = 0, asymmetric = 0, bad_sign = 0, bad_row_sum = 0;
  int not_dominant = 0;
  double max_interior_diagonal = 0.0, min_surface_diagonal = 1e300;
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const std::int32_t i = sys.particle[r];
    const double diagonal = entry.at({r, r});
    CHECK(diagonal > 0.0);
    if (is_surface(s, i)) {
      // Dirichlet row p_i = 0: a single (positive) diagonal entry and a zero right-hand side.
      ++n_surface;
      CHECK(sys.row_ptr[r + 1] - sys.row_ptr[r] == 1);
      CHECK(sys.rhs[r] == 0.0);
      min_surface_diagonal = std::min(min_surface_diagonal, diagonal);
      continue;
    }
    max_interior_diagonal = std::max(max_interior_diagonal, diagonal);
    bool touches_surface = false;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      touches_surface |= is_surface(s, s.neighbours().index[k]);
    double row_sum = 0.0, off_diagonal = 0.0;
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) {
      row_sum += sys.val[k];
      if (sys.col[k] == r) continue;
      off_diagonal += std::abs(sys.val[k]);
      // M-matrix: off-diagonal entries -w_ij with w_ij > 0 for every neighbour strictly inside the support.
      bad_sign += !(sys.val[k] < 0.0);
      // Symmetry: F_ij = F_ji and V_i = V_j, so A_ij = A_ji up to rounding (in fact bit for bit: the pair terms
      // are computed from r_ij and r_ji = -r_ij with the same floating-point operations). 1e-13 relative.
      const auto transpose = entry.find({sys.col[k], r});
      asymmetric += transpose == entry.end() || std::abs(transpose->second - sys.val[k]) > 1e-13 * std::abs(sys.val[k]);
    }
    // Weak diagonal dominance (with non-positive off-diagonals this makes A an M-matrix once a surface row pins
    // every connected patch); tolerance: rounding of a sum of ~20-80 terms.
    not_dominant += diagonal < off_diagonal * (1.0 - 1e-12);
    if (touches_surface) {
      // The weights of surface neighbours stay on the diagonal (p_s = 0): strictly dominant.
      ++n_next_to_surface;
      CHECK(row_sum > 1e-3 * diagonal);
    } else {
      // A constant pressure is annihilated: the row sums to zero up to rounding (~1e-15 relative per term).
      ++n_plain;
      bad_row_sum += std::abs(row_sum) > 1e-12 * diagonal;
    }
  }
  std::printf("dimension %d: PPE with %d rows: %d surface, %d next to the surface, %d others\n", Dim,
              static_cast<int>(sys.n_local), n_surface, n_next_to_surface, n_plain);
  CHECK(n_surface > 0);
  CHECK(n_next_to_surface > 0);
  CHECK(n_plain > n_surface);
  CHECK(asymmetric == 0);
  CHECK(bad_sign == 0);
  CHECK(bad_row_sum == 0);
  CHECK(not_dominant == 0);
  // A surface row is scaled like its neighbours' rows (d_i = sum_j w_ij over fluid j): it has about half a support
  // of fluid, so its diagonal lies between a quarter of and the largest interior diagonal.
  CHECK(min_surface_diagonal > 0.25 * max_interior_diagonal);

  // Source term of a row whose support is a full lattice of fluid, away from walls and surface (so that the wall
  // and surface terms vanish: no wall neighbour, m_i = 0 by symmetry): -(rho0/dt) div(u*)_i with
  // the divergence (1-9), sum_j V_j (u_j - u_i) . grad_i W_ij, evaluated here directly. For the linear u* that is
  // also m trace(A) with the lattice moment m (0.974 in 2D, 0.979 in 3D; see test_operators.cpp), so the sign of
  // the source is checked too: an expanding u* (trace(A) > 0) gives a negative right-hand side, i.e. a pressure
  // minimum that draws the fluid back.
  const auto u_star = make_u_star(s, true);
  std::int64_t full_support = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i) full_support = std::max(full_support, s.neighbours().count(i));
  int deep = 0;
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const std::int32_t i = sys.particle[r];
    bool clear = s.neighbours().count(i) == full_support && !is_surface(s, i);
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      clear &= isph::is_fluid(p.kind[j]) && !is_surface(s, j);
    }
    if (!clear) continue;
    ++deep;
    double div = 0.0;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k) {
      const std::int32_t j = s.neighbours().index[k];
      const isph::PairGeometry<Dim> pair(s.kernel, p.position[i], p.position[j]);
      div += s.volume(j) * (u_star[j] - u_star[i]).dot(pair.grad);
    }
    const double trace = velocity_gradient<Dim>().trace();
    // Agreement to rounding (the same sum): 1e-10 relative.
    CHECK(sys.rhs[r] == Approx(-(s.rho0 / dt) * div).epsilon(1e-10));
    // m within 3% of 1 (test_operators.cpp).
    CHECK(sys.rhs[r] == Approx(-(s.rho0 / dt) * trace).epsilon(0.03));
    CHECK(sys.rhs[r] < 0.0);
    if (deep > 20) break;
  }
  CHECK(deep > 0);
}

template <int Dim>
void check_hydrostatic_solution(const char* text) {
  const auto s = make_tank<Dim>(text);
  // u* = dt g for fluid and walls alike: no divergence, so the pressure is driven by the wall Neumann terms and the
  // free-surface consistency term m_i . G alone.
  const auto sys = assemble(s, make_u_star(s, false));
  isph::Case::PressureSolver options;
  options.rtol = 1e-12;
  options.max_iterations = 500;
  isph::PressureSolver solver(PETSC_COMM_WORLD, options);
  std::vector<PetscScalar> pressure(sys.n_local, 0.0);
  const auto result = solver.solve(sys, pressure);
  INFO("dimension " << Dim << ", solver " << solver.description() << ", reason "
                    << isph::converged_reason_name(result.reason) << ", residual " << result.residual);
  REQUIRE(result.reason > 0);

  const auto& p = s.particles;
  double y_top = -1e300;
  for (std::int32_t i : sys.particle) y_top = std::max(y_top, p.position[i][Dim - 1]);
  const double g = std::abs(s.gravity[Dim - 1]);
  const double p_bottom = s.rho0 * g * (y_top - s.dx / 2);
  double worst = 0.0;
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const double y = p.position[sys.particle[r]][Dim - 1];
    worst = std::max(worst, std::abs(pressure[r] - s.rho0 * g * (y_top - y)));
  }
  std::printf(
      "dimension %d: hydrostatic PPE solution, max |p - rho0 g (y_top - y)| = %.3e Pa (%.1e of the bottom "
      "pressure %.1f Pa)\n",
      Dim, worst, worst / p_bottom, p_bottom);
  // The linear hydrostatic field satisfies every row exactly: surface rows p = 0 on the top row y_top; interior
  // rows because the Neumann ghosts p_j = p_i + rho0 g . (r_j - r_i) reproduce it at the walls and m_i . G is
  // exactly what the missing neighbours above a cut support would contribute (ppe_assembly.hpp). What remains is
  // the solver's error: relative residual 1e-12 times cond(A) ~ (H/dx)^2 ~ 1e3 bounds it by ~1e-9 of p_bottom
  // (measured: 1e-13). The bound 1e-8 p_bottom is far below the O(dx/H) ~ 5% error a missing or wrongly signed
  // wall or surface term leaves.
  CHECK(worst < 1e-8 * p_bottom);
}

}  // namespace

TEST_CASE("PPE matrix of water in an open 2D tank is symmetric, zero-row-sum and an M-matrix", "[ppe]") {
  check_matrix_structure<2>(tank_2d);
}

TEST_CASE("PPE matrix of water in an open 3D tank is symmetric, zero-row-sum and an M-matrix", "[ppe]") {
  check_matrix_structure<3>(tank_3d);
}

TEST_CASE("PPE solved with PETSc gives hydrostatic pressure for still water in a 2D tank", "[ppe][petsc]") {
  check_hydrostatic_solution<2>(tank_2d);
}

TEST_CASE("PPE solved with PETSc gives hydrostatic pressure for still water in a 3D tank", "[ppe][petsc]") {
  check_hydrostatic_solution<3>(tank_3d);
}
