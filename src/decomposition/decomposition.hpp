#pragma once
// Domain decomposition: which MPI rank owns which particles, and how particles move between ranks.
//
// Terms used here and in neighbours/halo.hpp:
//   partition cell  a cell of a fixed lattice over the domain, at least one kernel support wide along every axis
//                   (on a periodic axis the period is cut into whole cells), so that a particle's neighbours lie in
//                   its own cell or in the 3^Dim - 1 cells around it. Positions outside the domain are clamped into
//                   its boundary cells, which keeps that property.
//   key             the Hilbert index of a partition cell (space_filling_curve.hpp).
//   splitters       P + 1 keys 0 = s_0 <= s_1 <= ... <= s_P = 2^(Dim bits): rank r owns the cells with keys in
//                   [s_r, s_{r+1}), one contiguous piece of the curve and therefore a compact piece of space (an
//                   empty range leaves a rank without particles, which every part of the code allows).
//   owner           of a point: the rank owning the partition cell it lies in.
//   weight          the cost of a particle: 1 + its neighbour count, times partition_wall_weight for a wall
//                   particle (a wall particle takes part in the neighbour search and the wall extrapolations, but has
//                   no pressure equation and is not integrated in time).
//   imbalance       the largest rank weight over the mean rank weight (1 is perfect balance).
//   migration       sending every owned particle whose cell belongs to another rank to that rank, with all its
//                   fields (Particles::for_each_field).
//   stray           an owned particle outside its rank's cells. Migration happens every neighbours.reorder_interval
//                   steps, together with the reorder by cell, because it changes the PPE row order just as the reorder
//                   does, and a BoomerAMG hierarchy can be reused only while the row order stays fixed
//                   (solvers/pressure_solver.hpp). In between, particles may stray, as long as they stay within one
//                   cell of their rank's cells (a stray farther out forces a migration at the next step); the halo
//                   accounts for them (OwnerTable below).
//
// The partitioner is ours, the one the issue allows next to Zoltan: the Hilbert order of the partition cells cut
// into P ranges of equal weight (as Zoltan's HSFC, and as Guo et al. 2018 partition ISPH particles). A rebalance
// computes the splitters in parallel, from each rank's cells sorted by key, an exclusive scan of the rank weights
// and one reduction of P keys: O(N/P log(N/P) + P) per rank. It runs when the imbalance at a migration exceeds
// partition_rebalance_threshold.
#include <array>
#include <cstdint>
#include <vector>

#include "core/communicator.hpp"
#include "core/vec.hpp"
#include "particles/particles.hpp"

namespace isph {

/// Partitioning parameters, read from PETSc options (docs/usage.md, "Running on several processes"):
///   -isph_rebalance_threshold  imbalance above which a migration step also recomputes the splitters (default 1.05)
///   -isph_partition_wall_weight  weight of a wall particle relative to a fluid one (default 0.1)
struct PartitionOptions {
  double rebalance_threshold = 1.05;
  double wall_weight = 0.1;
};

/// The options above from the PETSc options database (defaults where not given). Throws InputError for a value
/// out of range.
PartitionOptions partition_options_from_petsc();

template <int Dim>
class OwnerTable;

template <int Dim>
class Decomposition {
 public:
  using Cell = std::array<int, Dim>;

  /// Where one ghost copy of a particle must go: a rank (possibly this one, for a periodic image) and the periodic
  /// shift of the copy in whole periods per axis.
  struct Target {
    int rank = 0;
    std::array<std::int8_t, Dim> periods{};
    bool operator==(const Target& o) const { return rank == o.rank && periods == o.periods; }
  };

  /// A lattice over `domain` with cells at least `radius` wide; one range of the curve per rank of `comm`, the
  /// ranges equal in key space until the first distribution.
  Decomposition(const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius, Communicator comm,
                PartitionOptions options = {});

  const Communicator& comm() const { return comm_; }
  int n_ranks() const { return comm_.size(); }
  bool has_periodic_axes() const { return any_periodic_; }
  const PartitionOptions& options() const { return options_; }

  /// Width of a partition cell along axis d.
  double cell_size(int d) const { return cell_size_[d]; }
  /// The shift of a periodic image `periods` periods away.
  Vec<Dim> shift(const std::array<std::int8_t, Dim>& periods) const;

  Cell cell_of(const Vec<Dim>& x) const;
  std::uint64_t key_of(const Cell& c) const;
  int owner_of_key(std::uint64_t key) const;
  int owner_of_cell(const Cell& c) const { return comm_.size() == 1 ? 0 : owner_of_key(key_of(c)); }
  int owner(const Vec<Dim>& x) const { return owner_of_cell(cell_of(x)); }
  bool owns(const Vec<Dim>& x) const { return owner(x) == comm_.rank(); }

  const std::vector<std::uint64_t>& splitters() const { return splitters_; }
  /// Replace the splitters (a restart on the same number of ranks restores the partition it was written with).
  void set_splitters(const std::vector<std::uint64_t>& s);

  /// Weight of every owned particle from its kind alone (before neighbour counts are known).
  std::vector<double> kind_weights(const Particles<Dim>& p) const;

  // Collective operations (every rank of comm() must call them together).

  /// From the same complete particle set on every rank (a generated scene, a frame read back), keep this rank's
  /// share of a partition balanced by kind_weights(). Particle order within the rank is kept.
  void distribute_replicated(Particles<Dim>& p);
  /// Send every owned particle to the owner of its cell; `carried` (one value per owned particle) moves with the
  /// particles. Kept particles stay in order, received ones are appended by source rank. No ghosts allowed.
  /// Returns the number of particles that moved, over all ranks.
  std::int64_t migrate(Particles<Dim>& p, std::vector<double>* carried = nullptr);
  /// New splitters that cut the curve into ranges of equal total `weight` (one value per owned particle), then
  /// migrate to them. Returns the particles moved over all ranks (by both migrations).
  std::int64_t rebalance(Particles<Dim>& p, std::vector<double> weight);
  /// max over ranks of the summed weight / mean over ranks.
  double imbalance(const std::vector<double>& weight) const;
  /// Whether any rank has an owned particle farther than one cell from its rank's cells (`table` built for the
  /// owned particles' cells).
  bool has_far_strays(const Particles<Dim>& p, const OwnerTable<Dim>& table) const;

  /// Number of cells per axis, and whether axis d is periodic.
  int n_cells(int d) const { return n_cells_[d]; }
  bool periodic(int d) const { return periodic_[d]; }

 private:
  /// Splitters cutting the keys `keys` (sorted, distinct, with weights `w`, the first at global cumulative weight
  /// `prefix` of `total`) into P ranges of equal weight; each entry is this rank's candidate for s_q, q = 1..P-1,
  /// to be reduced with MIN over ranks.
  std::vector<std::uint64_t> splitter_candidates(const std::vector<std::uint64_t>& keys, const std::vector<double>& w,
                                                 double prefix, double total) const;
  /// Sorted distinct keys of the owned particles with their summed weights.
  void weighted_keys(const Particles<Dim>& p, const std::vector<double>& weight, std::vector<std::uint64_t>& keys,
                     std::vector<double>& w) const;

  Communicator comm_;
  PartitionOptions options_;
  Vec<Dim> origin_;
  Vec<Dim> period_;
  std::array<bool, Dim> periodic_;
  bool any_periodic_ = false;
  std::array<double, Dim> cell_size_{}, inv_cell_size_{};
  std::array<int, Dim> n_cells_{};
  int bits_ = 0;                          ///< the curve's grid is 2^bits_ cells per axis
  std::uint64_t key_end_ = 0;             ///< 2^(Dim bits_)
  std::vector<std::uint64_t> splitters_;  ///< P + 1 keys
};

/// The owners of the partition cells around a set of cells, tabulated once per neighbour update for what the halo
/// and the stray check ask about every particle's cell:
///
///   near(c)     the ranks owning c or a cell adjacent to it (across periodic faces too): the ranks whose particles
///               can lie in c, since no particle strays farther than one cell from its rank's cells.
///   targets(c)  the ghost copies a particle in cell c must make: for each cell u adjacent to c (or c itself),
///               unwrapped across periodic faces, a copy to every rank in near(u), shifted by the periods that bring
///               u back into the domain. Every particle within a support of a particle in u lies in a cell adjacent
///               to u, so each rank receives every particle (or periodic image) that can neighbour one of its own.
///
/// The table is indexed over the bounding box of the given cells, widened by two cells (the owners one and two
/// cells away are what near() and targets() need), but filled only around the occupied cells: a Hilbert index per
/// cell within two cells of a particle, not per particle and not per cell of the box.
template <int Dim>
class OwnerTable {
 public:
  using Cell = typename Decomposition<Dim>::Cell;
  using Target = typename Decomposition<Dim>::Target;

  /// Tabulate around the cells of the owned particles of `p`.
  void build(const Decomposition<Dim>& d, const Particles<Dim>& p);

  /// Whether this rank is in near(c); c must be a cell of one of the particles the table was built for.
  bool near_own(const Cell& c) const;
  /// Whether this rank owns the cell c itself (c as for near_own): a table lookup instead of a Hilbert index.
  bool own(const Cell& c) const { return active_ && me_ >= 0 && own_[index(c, 0)] != 0; }
  /// Append targets(c) to `out`, never (this rank, no shift); c as for near_own.
  void targets(const Cell& c, std::vector<Target>& out) const;
  /// Whether any target can exist (several ranks or a periodic axis).
  bool active() const { return active_; }

 private:
  std::size_t index(const Cell& c, int widen) const;  ///< linear index of c in the box widened by `widen` cells

  const Decomposition<Dim>* d_ = nullptr;
  bool active_ = false;
  Cell lo_{}, hi_{};                 ///< the bounding box of the cells
  std::vector<int> ranks_;           ///< the distinct owners in the widened box; bit k of a mask is ranks_[k]
  int me_ = -1;                      ///< this rank's bit, -1 if it owns nothing nearby
  std::size_t words_ = 1;            ///< 64-bit words per mask
  std::vector<std::uint64_t> near_;  ///< near() mask of every cell of the box widened by one
  std::vector<char> own_;            ///< whether this rank owns each occupied cell of the box itself
  // Scratch of build(), kept so that its storage is reused from one neighbour update to the next.
  std::vector<Cell> cells_, occupied_;  ///< the cell of every particle; the occupied cells, each once
  std::vector<int> owner_bit_;          ///< owners over the box widened by two (-2: not computed, -1: no cell)
  std::vector<char> near_done_;         ///< near_ computed, over the box widened by one
};

}  // namespace isph
