#pragma once
// Everything a scheme needs to evaluate SPH sums: the particles, the kernel, the neighbour search (cell grid,
// neighbour list, periodic ghosts), the wall groups and the physical constants of the case. Schemes (solvers/)
// hold a reference to one ParticleSystem and read and update its fields.
#include <array>
#include <cstdint>
#include <vector>

#include "case/case.hpp"
#include "core/communicator.hpp"
#include "core/vec.hpp"
#include "geometry/scene.hpp"
#include "kernels/kernel.hpp"
#include "neighbours/neighbour_search.hpp"
#include "particles/particles.hpp"

namespace isph {

template <int Dim>
class ParticleSystem {
 public:
  ParticleSystem(const Case& c, Scene<Dim> scene, Communicator comm = Communicator());

  /// Rebuild ghosts, the cell grid and the neighbour lists for the current positions (NeighbourSearch::update).
  /// Collective.
  void update_neighbours(std::int64_t step) { search_.update(particles, step); }
  /// The same for positions that moved since the last update within a step (ISPH's mid-step update came first):
  /// no scheduled reorder, so the order of the particles changes at most once per step. Collective.
  void refresh_neighbours() { search_.update(particles, -1); }

  /// `particles` holds the same complete set on every rank (after a restart read the frame): keep this rank's
  /// share. The constructor does this for the generated particles. Collective.
  void distribute() { search_.distribute(particles); }

  /// Neighbour rows of the owned particles, periodic ghosts and the cell grid, as of the last update.
  const NeighbourList& neighbours() const { return search_.list(); }
  const Halo<Dim>& halo() const { return search_.halo(); }
  const CellGrid<Dim>& grid() const { return search_.grid(); }
  /// Reorders of the particles by cell (and migrations between ranks) so far: the PPE row order changes with each.
  std::int64_t reorder_count() const { return search_.reorder_count(); }
  const Decomposition<Dim>& decomposition() const { return search_.decomposition(); }
  Decomposition<Dim>& decomposition() { return search_.decomposition(); }
  const PartitionStats& partition_stats() const { return search_.partition_stats(); }

  /// Whether this rank owns the point x: it then holds every particle within one support of x, owned or ghost, so
  /// that a sum over the particles around x (a probe, a gauge sample) is complete here and is made on this rank
  /// only. Always true on one rank.
  bool owns_point(const Vec<Dim>& x) const { return search_.decomposition().owns(x); }

  /// Inside the domain along every non-periodic axis (a periodic axis wraps at the next neighbour update).
  bool inside_domain(const Vec<Dim>& x) const {
    for (int d = 0; d < Dim; ++d)
      if (!periodic[d] && !(x[d] >= domain.lo[d] && x[d] <= domain.hi[d])) return false;
    return true;
  }

  /// Volume V_j = m_j / rho_j.
  double volume(std::size_t j) const { return particles.mass[j] / particles.density[j]; }

  std::size_t n_owned() const { return particles.n_owned(); }

  /// Counts over all processes.
  std::int64_t global_count(Kind k) const { return comm.sum(static_cast<std::int64_t>(particles.count_kind(k))); }

  Particles<Dim> particles;
  std::vector<WallGroup<Dim>> groups;
  const Box<Dim> domain;
  std::vector<Box<Dim>> tank_interiors;
  const std::array<bool, Dim> periodic;
  Kernel<Dim> kernel;
  Communicator comm;

  double dx;            ///< initial particle spacing
  double rho0;          ///< reference density
  double nu;            ///< kinematic viscosity
  Vec<Dim> gravity;     ///< gravitational acceleration (balanced by hydrostatic pressure at walls)
  Vec<Dim> body_force;  ///< additional body force per unit mass (e.g. a channel-flow drive)
  double fluid_height;  ///< initial vertical extent of the fluid
  double fluid_top;     ///< initial height of the fluid surface

 private:
  NeighbourSearch<Dim> search_;
};

}  // namespace isph
