// The pressure Poisson equation as assembled by solvers/ppe_assembly.hpp (book eqs. 1-6, 1-8, 1-9, 1-10), for
// still water in an open tank: structure of the matrix (fluid rows then wet wall rows, symmetric fluid-fluid
// couplings, zero row sums, Dirichlet rows at the surface, M-matrix signs, Adami wall rows), the divergence
// source, and the hydrostatic pressure that solving it with PETSc (solvers/pressure_solver.hpp) must give.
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
#include "operators/lattice_sums.hpp"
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

/// The depth of the free surface above the top row's centres: p = rho0 g depth there (the scheme's default
/// free_surface.surface_offset of half a spacing).
template <int Dim>
double surface_depth(const ParticleSystem<Dim>& s) {
  return 0.5 * s.dx;
}

template <int Dim>
PpeSystem assemble(const ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& u_star, bool diagonal_first = false) {
  // Walls at rest with their geometric normals; surface particles carry rho0 g depth, the flat surface's value.
  isph::WallMotion<Dim> walls;
  walls.acceleration.assign(s.particles.size(), Vec<Dim>::Zero());
  walls.normal = s.particles.wall_normal;
  isph::PpeInput<Dim> in;
  in.u_star = u_star;
  in.wall_motion = &walls;
  in.dirichlet.assign(s.particles.size(), s.rho0 * std::abs(s.gravity[Dim - 1]) * surface_depth(s));
  in.source.assign(s.n_owned(), 0.0);
  // The plain Laplacian (1-8), whose lattice values the checks below know (the scheme divides it by its lattice
  // factor, laplacian_scale = 1/c; the structure checked here is the same).
  PpeSystem sys;
  sys.diagonal_first = diagonal_first;
  isph::number_ppe_rows(s, sys);
  isph::assemble_ppe(s, in, dt, sys);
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

  // Numbering: one row per owned fluid particle in particle order, then one per wall particle with a fluid
  // neighbour (wet) or with a wet wall neighbour (the margin that keeps the set from step to step); none for the
  // other walls.
  const std::size_t n_fluid = p.count_kind(isph::Kind::fluid);
  const auto wet = [&](std::size_t i) {
    bool w = false;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      w |= isph::is_fluid(p.kind[s.neighbours().index[k]]);
    return isph::is_wall(p.kind[i]) && w;
  };
  std::size_t n_wet = 0, n_margin = 0, n_dry = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (!isph::is_wall(p.kind[i])) continue;
    bool near = wet(i);
    n_wet += near;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i) && !near; ++k) near = wet(s.neighbours().index[k]);
    n_margin += near && !wet(i);
    n_dry += !near;
    CHECK((sys.row_of[i] >= 0) == near);
  }
  REQUIRE(n_wet > 0);
  REQUIRE(n_margin > 0);
  REQUIRE(n_dry > 0);  // the tank's outer wall layers far from the water
  REQUIRE(sys.n_local == static_cast<PetscInt>(n_fluid + n_wet + n_margin));
  REQUIRE(sys.n_global == sys.n_local);  // one process
  REQUIRE(sys.row_start == 0);
  REQUIRE(sys.row_ptr.size() == sys.particle.size() + 1);
  REQUIRE(sys.rhs.size() == sys.particle.size());
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    REQUIRE(sys.row_of[sys.particle[r]] == r);
    REQUIRE(isph::is_fluid(p.kind[sys.particle[r]]) == (r < static_cast<PetscInt>(n_fluid)));
  }
  CHECK(sys.n_pinned == 0);  // every patch of this tank touches the surface

  std::map<std::pair<PetscInt, PetscInt>, double> entry;
  for (PetscInt r = 0; r < sys.n_local; ++r)
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) {
      REQUIRE(sys.col[k] >= 0);
      REQUIRE(sys.col[k] < sys.n_global);
      // No column twice in a row, and columns in increasing order: PETSc's AIJ layout, which the pressure solver
      // makes its matrix on without a copy (ppe_assembly.hpp).
      REQUIRE(entry.emplace(std::make_pair(r, sys.col[k]), sys.val[k]).second);
      if (k > sys.row_ptr[r]) REQUIRE(sys.col[k] > sys.col[k - 1]);
    }

  int n_surface = 0, n_plain = 0, n_next_to_surface = 0, n_wall = 0, asymmetric = 0, bad_sign = 0, bad_row_sum = 0,
      bad_wall_row = 0, not_dominant = 0;
  double max_interior_diagonal = 0.0, min_surface_diagonal = 1e300;
  const double wall_scale = isph::lattice_row_scale(s.kernel, s.dx);
  const double p_surface = s.rho0 * std::abs(s.gravity[Dim - 1]) * surface_depth(s);
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const std::int32_t i = sys.particle[r];
    const double diagonal = entry.at({r, r});
    CHECK(diagonal > 0.0);
    double row_sum = 0.0, off_diagonal = 0.0;
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) {
      row_sum += sys.val[k];
      if (sys.col[k] == r) continue;
      off_diagonal += std::abs(sys.val[k]);
      // M-matrix: off-diagonal entries -w_ij (fluid rows) or -k a_wf (wall rows), negative.
      bad_sign += !(sys.val[k] < 0.0);
    }
    if (isph::is_wall(p.kind[i])) {
      // Adami row k (p_w - sum_f a_wf p_f): diagonal k, the weights a_wf of its unknown fluid neighbours summing
      // to at most 1 (to 1 exactly, up to rounding, where no fluid neighbour is on the surface). A margin wall
      // (no fluid neighbour) has the row k p_w = 0.
      ++n_wall;
      if (!wet(i)) {
        CHECK(sys.row_ptr[r + 1] - sys.row_ptr[r] == 1);
        CHECK(sys.rhs[r] == 0.0);
      }
      bad_wall_row += std::abs(diagonal - wall_scale) > 1e-12 * wall_scale || off_diagonal > wall_scale * (1 + 1e-12);
      continue;
    }
    if (is_surface(s, i)) {
      // Dirichlet row d_i p_i = d_i p_D: a single (positive) diagonal entry.
      ++n_surface;
      CHECK(sys.row_ptr[r + 1] - sys.row_ptr[r] == 1);
      CHECK(sys.rhs[r] == Approx(diagonal * p_surface).epsilon(1e-14));
      min_surface_diagonal = std::min(min_surface_diagonal, diagonal);
      continue;
    }
    max_interior_diagonal = std::max(max_interior_diagonal, diagonal);
    bool touches_surface = false;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      touches_surface |= is_surface(s, s.neighbours().index[k]);
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) {
      if (sys.col[k] == r || !isph::is_fluid(p.kind[sys.particle[sys.col[k]]])) continue;
      // Fluid-fluid couplings are symmetric: F_ij = F_ji and V_i = V_j, so A_ij = A_ji up to rounding (in fact bit
      // for bit: the pair terms come from r_ij and r_ji = -r_ij with the same operations). 1e-13 relative.
      const auto transpose = entry.find({sys.col[k], r});
      asymmetric += transpose == entry.end() || std::abs(transpose->second - sys.val[k]) > 1e-13 * std::abs(sys.val[k]);
    }
    // Weak diagonal dominance (with non-positive off-diagonals this makes A an M-matrix once a Dirichlet row pins
    // every connected patch); tolerance: rounding of a sum of ~20-80 terms.
    not_dominant += diagonal < off_diagonal * (1.0 - 1e-12);
    if (touches_surface) {
      // The weights of surface neighbours stay on the diagonal (their pressure is known): strictly dominant.
      ++n_next_to_surface;
      CHECK(row_sum > 1e-3 * diagonal);
    } else {
      // A constant pressure is annihilated: the row sums to zero up to rounding (~1e-15 relative per term).
      ++n_plain;
      bad_row_sum += std::abs(row_sum) > 1e-12 * diagonal;
    }
  }
  std::printf("dimension %d: PPE with %d rows: %d surface, %d next to the surface, %d others, %d walls (%d wet)\n", Dim,
              static_cast<int>(sys.n_local), n_surface, n_next_to_surface, n_plain, n_wall, static_cast<int>(n_wet));
  CHECK(n_surface > 0);
  CHECK(n_next_to_surface > 0);
  CHECK(n_plain > n_surface);
  CHECK(n_wall == static_cast<int>(n_wet + n_margin));
  CHECK(asymmetric == 0);
  CHECK(bad_sign == 0);
  CHECK(bad_row_sum == 0);
  CHECK(bad_wall_row == 0);
  CHECK(not_dominant == 0);
  // A surface row is scaled like its neighbours' rows (d_i = sum_j w_ij): it has about half a support, so its
  // diagonal lies between a quarter of and the largest interior diagonal.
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
    if (!isph::is_fluid(p.kind[i])) continue;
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
  // u* = dt g for fluid and walls alike: no divergence, so the pressure is driven by the surface values, the wall
  // rows' hydrostatic continuation and the free-surface consistency term m_i . G alone.
  // Each way of handing the matrix to PETSc (-ppe_assembly) must give the same matrix, hence the same answer.
  const char* assembly = GENERATE("arrays", "rows", "coo", "hypre");
  REQUIRE(PetscOptionsSetValue(nullptr, "-ppe_assembly", assembly) == 0);
  isph::Case::PressureSolver options;
  options.rtol = 1e-12;
  options.max_iterations = 500;
  isph::PressureSolver solver(PETSC_COMM_WORLD, options);
  REQUIRE(PetscOptionsClearValue(nullptr, "-ppe_assembly") == 0);
  const auto sys = assemble(s, make_u_star(s, false), solver.diagonal_first());
  if (solver.diagonal_first())  // hypre's layout: each row starts with its diagonal, the rest increasing
    for (PetscInt r = 0; r < sys.n_local; ++r) {
      REQUIRE(sys.col[sys.row_ptr[r]] == sys.row_start + r);
      for (PetscInt k = sys.row_ptr[r] + 2; k < sys.row_ptr[r + 1]; ++k) REQUIRE(sys.col[k] > sys.col[k - 1]);
    }
  std::vector<PetscScalar> pressure(sys.n_local, 0.0);
  const auto result = solver.solve(sys, pressure);
  INFO("dimension " << Dim << ", assembly " << assembly << ", solver " << solver.description() << ", reason "
                    << isph::converged_reason_name(result.reason) << ", residual " << result.residual);
  REQUIRE(result.reason > 0);

  const auto& p = s.particles;
  double y_top = -1e300;
  for (std::int32_t i : sys.particle)
    if (isph::is_fluid(p.kind[i])) y_top = std::max(y_top, p.position[i][Dim - 1]);
  const double g = std::abs(s.gravity[Dim - 1]);
  const double eta = y_top + surface_depth(s);  // the free surface
  const double p_bottom = s.rho0 * g * eta;
  double worst = 0.0;
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const std::int32_t i = sys.particle[r];
    const double y = p.position[i][Dim - 1];
    bool wet = isph::is_fluid(p.kind[i]);
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      wet |= isph::is_fluid(p.kind[s.neighbours().index[k]]);
    // A margin wall row (no fluid neighbour, number_ppe_rows) is p = 0 by construction, read by no fluid row.
    const double expected = wet ? s.rho0 * g * (eta - y) : 0.0;
    worst = std::max(worst, std::abs(pressure[r] - expected));
  }
  std::printf(
      "dimension %d, -ppe_assembly %s: hydrostatic PPE solution, max |p - rho0 g (eta - y)| = %.3e Pa (%.1e of "
      "the bottom pressure %.1f Pa), fluid and wall rows\n",
      Dim, assembly, worst, worst / p_bottom, p_bottom);
  // The linear hydrostatic field satisfies every row exactly: surface rows p = rho0 g depth on the top row;
  // interior rows because m_i . G is exactly what the missing neighbours above a cut support would contribute;
  // wall rows because Adami's extrapolation with the normal gradient and the fluid's own gradient along the wall
  // (the fluid is at rest: rho0 g both ways) is exact for a linear field (ppe_assembly.hpp). What remains is the
  // solver's error: relative residual 1e-12 times cond(A) ~ (H/dx)^2 ~ 1e3 bounds it by ~1e-9 of p_bottom. The
  // bound 1e-8 p_bottom is far below the O(dx/H) ~ 5% error a missing or wrongly signed wall or surface term leaves.
  CHECK(worst < 1e-8 * p_bottom);
}

template <int Dim>
void check_numbering_kept(const char* text) {
  // The rows stay numbered as they were while the particle order stays and the wall rows hold every wet wall: the
  // pressure solver keeps its AMG hierarchy only while `numbering` stays (pressure_solver.cpp, needs_setup).
  const auto s = make_tank<Dim>(text);
  PpeSystem sys;
  isph::number_ppe_rows(s, sys);
  const auto first = sys.numbering;
  const auto particle = sys.particle;
  isph::number_ppe_rows(s, sys);
  CHECK(sys.numbering == first);
  CHECK(sys.particle == particle);
  // A wet wall missing from the set (as when the fluid reaches a wall beyond the margin) renumbers, and the new
  // set holds it again.
  std::size_t wet_wall = s.n_owned();
  for (std::size_t i = 0; i < s.n_owned() && wet_wall == s.n_owned(); ++i) {
    if (!isph::is_wall(s.particles.kind[i])) continue;
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i); ++k)
      if (isph::is_fluid(s.particles.kind[s.neighbours().index[k]])) wet_wall = i;
  }
  REQUIRE(wet_wall < s.n_owned());
  sys.wall_row[wet_wall] = 0;
  isph::number_ppe_rows(s, sys);
  CHECK(sys.numbering == first + 1);
  CHECK(sys.particle == particle);
  CHECK(sys.row_of[wet_wall] >= 0);
}

}  // namespace

TEST_CASE("PPE rows keep their numbers from step to step while the wall rows cover the wet walls", "[ppe]") {
  check_numbering_kept<2>(tank_2d);
  check_numbering_kept<3>(tank_3d);
}

TEST_CASE("PPE matrix of water in an open 2D tank: fluid and Adami wall rows, zero row sums, an M-matrix", "[ppe]") {
  check_matrix_structure<2>(tank_2d);
}

TEST_CASE("PPE matrix of water in an open 3D tank: fluid and Adami wall rows, zero row sums, an M-matrix", "[ppe]") {
  check_matrix_structure<3>(tank_3d);
}

TEST_CASE("PPE solved with PETSc gives hydrostatic pressure for still water in a 2D tank", "[ppe][petsc]") {
  check_hydrostatic_solution<2>(tank_2d);
}

TEST_CASE("PPE solved with PETSc gives hydrostatic pressure for still water in a 3D tank", "[ppe][petsc]") {
  check_hydrostatic_solution<3>(tank_3d);
}
