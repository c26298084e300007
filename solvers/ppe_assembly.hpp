#pragma once
// Assembly of the pressure Poisson equation (book eqs. 1-6, 1-8, 1-9, 1-10) for the ISPH projection.
//
// Unknowns are the pressures of the owned fluid particles, numbered in particle order after the rows of lower
// ranks, so that almost every coupling is on-process. With w_ij = -2 V_j F_ij > 0 the weights of the Laplacian
// (1-8), row i of A p = b is
//
//   interior particle:  sum_j w_ij (p_i - p_j) = -(rho0/dt) div(u*)_i + m_i . G                  (1-6, 1-8, 1-9)
//       fluid j off the surface   -> matrix entries  A_ii += w_ij,  A_ij -= w_ij
//       fluid j on the surface    -> A_ii += w_ij  (p_j = 0, Dirichlet)
//       wall j                    -> b_i -= w_ij Gw_i . r_ij   (Neumann ghost p_j = p_i + Gw_i . (r_j - r_i))
//   surface particle:   d_i p_i = 0 with d_i = sum_j w_ij (an identity row scaled like its neighbours)
//
// * The divergence (1-9) runs over fluid and wall neighbours, walls with their virtual u* = v_w + dt g, so fluid
//   resting on a wall sees no source and fluid moving into a wall sees compression (IsphScheme::predict).
// * Gw_i = rho0 (g - a_w) is the pressure gradient the walls next to particle i impose: the Neumann condition
//   dp/dn = rho0 (g - a_w) . n of a hydrostatically loaded, possibly accelerating wall.
// * m_i = sum_j w_ij r_ij vanishes in a full support. Where the free surface cuts the support, sum_j w_ij (p_i - p_j)
//   equals m_i . grad p for a linear pressure; the term m_i . G with G = rho0 g makes the discrete operator exact
//   for hydrostatic pressure there (docs/theory.md, "consistency at the free surface").
//
// A = -lap is symmetric (uniform V, F_ij = F_ji), an M-matrix, and positive definite because every connected patch
// of fluid touches at least one surface row: CG with BoomerAMG is the solver that fits. Surface rows stay in the
// system so that its size does not change when particles join or leave the surface.
#include <petscsys.h>

#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// The assembled local rows of the PPE in compressed-row form with global column numbers.
struct PpeSystem {
  PetscInt n_local = 0;  ///< rows owned by this process
  PetscInt n_global = 0;
  PetscInt row_start = 0;  ///< global number of the first local row
  std::vector<PetscInt> row_ptr{0};
  std::vector<PetscInt> col;
  std::vector<PetscScalar> val;
  std::vector<PetscScalar> rhs;
  std::vector<std::int32_t> particle;  ///< owned particle of each local row
  std::vector<PetscInt> row_of;        ///< global row of every particle (owned and ghost), -1 for walls
  bool has_dirichlet = true;           ///< some process has a surface row; otherwise p is defined up to a constant
  std::int64_t ordering = 0;           ///< changes whenever the particle behind a row may have changed (reorder)
};

/// Number the fluid particles (rows) and fill `sys.row_of` for owned and ghost particles.
template <int Dim>
void number_ppe_rows(const ParticleSystem<Dim>& s, PpeSystem& sys);

/// Assemble A and b as above. `u_star` holds the intermediate velocity of every particle (walls: their virtual
/// u*), `wall_gradient` the wall pressure gradient Gw_i of every owned fluid particle.
template <int Dim>
void assemble_ppe(const ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& u_star,
                  const std::vector<Vec<Dim>>& wall_gradient, double dt, PpeSystem& sys);

}  // namespace isph
