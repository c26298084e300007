#pragma once
// The neighbour data of a particle set and the rule that rebuilds it every step: the domain decomposition over MPI
// ranks (Decomposition), ghosts (Halo: periodic images and copies from other ranks), the cell grid (CellGrid) and
// the neighbour list (NeighbourList), with a periodic reorder of the owned particles by cell for memory locality.
//
//   update(particles, step):  drop ghosts -> wrap positions along periodic axes
//                             -> [every reorder_interval steps, or when a particle strayed too far: migrate particles
//                                 to their owner ranks, first recomputing the partition if the load imbalance
//                                 exceeds the threshold; then sort owned particles by cell]
//                             -> rebuild ghosts -> bucket owned + ghosts -> neighbour rows of the owned particles
//
// Owned particles are [0, n_owned()), ghosts after them (particles/particles.hpp); only owned particles get a
// neighbour row, and their neighbours may be owned or ghosts. Migration and reorder happen at the same steps
// because both change the order of the owned particles, hence the PPE row order (reorder_count()).
#include <array>
#include <cstdint>
#include <vector>

#include "core/communicator.hpp"
#include "core/vec.hpp"
#include "decomposition/decomposition.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/halo.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"

namespace isph {

/// What the decomposition did over a run, for summary.json (local counts; the driver reduces them).
struct PartitionStats {
  std::int64_t checks = 0;      ///< migration steps (imbalance measured)
  std::int64_t rebalances = 0;  ///< migration steps that recomputed the splitters
  std::int64_t migrated = 0;    ///< particles moved between ranks, all ranks, whole run
  double imbalance_sum = 0.0, imbalance_max = 0.0, imbalance_last = 1.0;  ///< over the checks
  std::int64_t updates = 0;                                               ///< neighbour updates
  std::int64_t remote_ghosts = 0;      ///< ghosts received from other ranks, summed over updates (this rank)
  std::int64_t sent = 0;               ///< copies sent to other ranks, summed over updates (this rank)
  std::int64_t max_remote_ghosts = 0;  ///< largest ghost count received at one update (this rank)
};

template <int Dim>
class NeighbourSearch {
 public:
  /// `domain` and `periodic` give the periodic axes and their periods; `radius` is the kernel support radius;
  /// `reorder_interval` the steps between reorders by cell (0: never); `comm` the ranks the particles are
  /// distributed over.
  NeighbourSearch(const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius, int reorder_interval,
                  Communicator comm = Communicator(), PartitionOptions partition = {});

  /// The particles are the same complete set on every rank (generated, or read from a frame): keep this rank's
  /// share (collective; nothing to do on one rank).
  void distribute(Particles<Dim>& particles);

  /// Rebuild ghosts, the cell grid and the neighbour lists for the current positions; at steps that are a
  /// multiple of the reorder interval, first migrate (several ranks) and reorder the owned particles by cell.
  /// A negative step never reorders on schedule (a refresh between steps; strays still migrate). Collective.
  void update(Particles<Dim>& particles, std::int64_t step);

  const NeighbourList& list() const { return list_; }
  const Halo<Dim>& halo() const { return halo_; }
  const CellGrid<Dim>& grid() const { return grid_; }
  const Decomposition<Dim>& decomposition() const { return decomposition_; }
  Decomposition<Dim>& decomposition() { return decomposition_; }
  const PartitionStats& partition_stats() const { return stats_; }
  /// Reorders and migrations so far: the PPE row order changes with each.
  std::int64_t reorder_count() const { return reorder_count_; }

 private:
  /// The box the grid covers: the domain, widened across periodic faces by the depth of the ghost layer there.
  Box<Dim> grid_box() const;
  /// Wrap owned particles back into the domain along periodic axes: one that left through a face re-enters through
  /// the other.
  void wrap_periodic(Particles<Dim>& particles) const;
  /// Migrate to the owners, after recomputing the partition if the imbalance exceeds the threshold.
  void migrate(Particles<Dim>& particles);

  Box<Dim> domain_;
  std::array<bool, Dim> periodic_;
  double radius_;
  int reorder_interval_;
  std::int64_t reorder_count_ = 0;
  Decomposition<Dim> decomposition_;
  OwnerTable<Dim> owners_;  ///< around the owned particles' cells, rebuilt every update
  CellGrid<Dim> grid_;
  NeighbourList list_;
  Halo<Dim> halo_;
  std::vector<double> weights_;  ///< partition weight of every owned particle, from the last neighbour list
  PartitionStats stats_;
};

}  // namespace isph
