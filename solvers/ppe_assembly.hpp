#pragma once
// Assembly of the pressure Poisson equation (book eqs. 1-6, 1-8, 1-9, 1-10) for the ISPH projection.
//
// Unknowns are the pressures of the owned fluid particles and of the owned *wet* wall particles (walls with at
// least one fluid neighbour), numbered in particle order after the rows of lower ranks, so that almost every
// coupling is on-process. With w_ij = -2 V_j F_ij > 0 the weights of the Laplacian (1-8):
//
//   interior fluid particle i:
//       sum_j w_ij (p_i - p_j) = -(rho0/dt) div(u*)_i + m_i . G + s_i                      (1-6, 1-8, 1-9)
//       with w_ij = -2 V_j F_ij / c, the Laplacian (1-8) divided by its lattice factor c (0.963 for Wendland C2
//       at h = 1.3 dx), so that it is exact for a quadratic on the lattice (the plain (1-8) makes the dynamic
//       pressure 1/c too large). The divergence (1-9) is the plain one: its kernel-gradient-corrected form was
//       measured and not adopted (docs/theory.md, "Why these choices")
//       over fluid and wall neighbours j; a surface neighbour's pressure is its known Dirichlet value (moved to
//       the right-hand side), every other neighbour's is an unknown
//   surface fluid particle:  d_i p_i = d_i p_D,i   (a Dirichlet row scaled like its neighbours', d_i = sum_j w_ij)
//   wet wall particle w:     k (p_w - sum_f a_wf p_f) = k sum_f a_wf G_wf . (r_w - r_f),
//                            a_wf = W_wf / sum_f W_wf over the fluid neighbours f       (Adami et al. 2012, eq. 27)
//                            G_wf: normal to the wall rho0 (g - a_w) . n_w, along it the fluid's own gradient
//                            (wall_pressure_gradient() in boundary/wall_boundary.hpp)
//
// * The wall rows are Adami, Hu & Adams' (2012) extrapolation solved together with the fluid: a wall particle
//   carries the kernel average of the fluid pressure around it, continued by the pressure gradient. A fluid
//   particle pressed against a wall raises the pressure of the walls next to it with its own, so the wall pushes
//   back harder the closer it is pressed; and fluid moving along a wall feels no force from it beyond the normal
//   condition, since along the wall the fluid's own gradient is continued.
//   k = the diagonal of an interior fluid row on the lattice, so that wall and fluid rows have the same scale.
// * The divergence (1-9) runs over fluid and wall neighbours, walls with their virtual u* = v_w + dt g, so fluid
//   resting on a wall sees no source and fluid moving into a wall sees compression (IsphScheme::predict).
// * m_i = sum_j w_ij r_ij vanishes in a full support. Where the free surface cuts the support, sum_j w_ij (p_i -
//   p_j) equals m_i . grad p for a linear pressure; the term m_i . G with G = rho0 g makes the discrete operator
//   exact for hydrostatic pressure there (docs/theory.md, "consistency at the free surface").
// * s_i is the density-invariance source of the scheme (IsphScheme, docs/theory.md), zero where not used.
// * A connected set of rows with no Dirichlet row and no Dirichlet neighbour (fluid enclosed by walls: a periodic
//   channel, a drop in a closed box) defines p only up to a constant; its first row is pinned to its present
//   pressure, which makes the matrix non-singular without changing the pressure gradient the fluid sees.
//
// The wall rows make A non-symmetric (a_wf != w_fw); it keeps positive diagonals, non-positive off-diagonals and
// zero row sums (an M-matrix), which BoomerAMG handles; the Krylov method is GMRES (pressure_solver.hpp). Surface
// rows stay in the system so that its size does not change when particles join or leave the surface.
#include <petscsys.h>

#include <cstdint>
#include <vector>

#include "boundary/wall_boundary.hpp"
#include "core/vec.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// The assembled local rows of the PPE in compressed-row form with global column numbers, each row's columns in
/// increasing order without repeats (the layout of PETSc's AIJ, which the pressure solver hands its arrays to),
/// or, with `diagonal_first`, the diagonal entry first and the other columns after it in increasing order (the
/// layout of hypre's ParCSR diagonal block, for -ppe_assembly hypre).
struct PpeSystem {
  /// Index into col/val of local row r's diagonal entry.
  PetscInt diagonal(PetscInt r) const;

  bool diagonal_first = false;  ///< set before assemble_ppe (PressureSolver::diagonal_first())

  PetscInt n_local = 0;  ///< rows owned by this process
  PetscInt n_global = 0;
  PetscInt row_start = 0;  ///< global number of the first local row
  std::vector<PetscInt> row_ptr{0};
  std::vector<PetscInt> col;
  std::vector<PetscScalar> val;
  std::vector<PetscScalar> rhs;
  std::vector<std::int32_t> particle;  ///< owned particle of each local row (fluid first, then walls)
  std::vector<PetscInt> row_of;        ///< global row of every particle (owned and ghost), -1 for walls without one
  std::int64_t n_pinned = 0;           ///< rows pinned because their connected set has no Dirichlet value
  /// Changes whenever the particle behind a row may have changed (a reorder, or a new set of wall rows); the
  /// pressure solver rebuilds its preconditioner then.
  std::int64_t numbering = 0;
  std::int64_t reorder_at_numbering = -1;  ///< ParticleSystem::reorder_count() when the rows were last numbered
  std::vector<char> wall_row;              ///< owned particles: 1 for a wall with a row
};

/// What the scheme supplies besides the particles.
template <int Dim>
struct PpeInput {
  std::vector<Vec<Dim>> u_star;  ///< intermediate velocity of every particle (walls: virtual u*)
  /// The walls' prescribed motion now: the acceleration and normal of every owned wall particle (read, not
  /// copied: the scheme's own WallMotion).
  const WallMotion<Dim>* wall_motion = nullptr;
  std::vector<double> dirichlet;  ///< every particle: the pressure of a surface particle's row
  std::vector<double> source;     ///< owned particles: s_i, the density-invariance source (or 0)
  double laplacian_scale = 1.0;   ///< 1/c, c the lattice factor of (1-8) (lattice_sums.hpp)
};

/// Number the rows (owned fluid particles, then owned walls near the fluid) and fill `sys.row_of` for owned and
/// ghosts. The wall rows are the wet walls (a fluid neighbour) and their wall neighbours, kept from one call to the
/// next while the particle order stays and they still hold every wet wall: the number of unknowns then stays the
/// same from step to step, so the pressure solver can reuse its AMG hierarchy (a wall getting wet or dry would
/// otherwise change the size, and force a new hierarchy, almost every step of a dam break). A wall row without a
/// fluid neighbour is the identity with p = 0 (no fluid particle reads it).
template <int Dim>
void number_ppe_rows(const ParticleSystem<Dim>& s, PpeSystem& sys);

/// Assemble A and b as above; the particles' present pressures give the value of pinned rows.
template <int Dim>
void assemble_ppe(const ParticleSystem<Dim>& s, const PpeInput<Dim>& in, double dt, PpeSystem& sys);

/// k of the wall rows: the diagonal sum_j w_ij of a particle on the full lattice of spacing dx.
template <int Dim>
double lattice_row_scale(const Kernel<Dim>& kernel, double dx);

}  // namespace isph
