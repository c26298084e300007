#pragma once
// Ghost particles: periodic images (book section 4.6) and copies of particles owned by other MPI ranks.
//
// Terms (as in Cabana's halo): an *export* is an owned particle copied to some rank, possibly this one (a periodic
// image), with a periodic shift; an *import* is the ghost that copy becomes. A ghost is read-only: neighbour sums, the
// PPE and every operator see it like any other particle, so periodic faces and rank boundaries need no special case in
// their loops. Ghosts are appended after the owned particles (Particles: owned first, ghosts after), grouped by source
// rank in increasing rank order (this rank's own periodic images at this rank's place in that order); within a source,
// in the source's particle order, so the layout is deterministic.
//
// Which particles are exported (OwnerTable::targets, decomposition.hpp): a particle goes to every rank that owns a
// partition cell within two cells of the particle's own cell, through a cell adjacent to it (across a periodic face
// as an image shifted by the period). Partition cells are at least one support wide and no particle strays more
// than one cell from its rank's cells, so every particle within one support of a particle a rank owns, or of a
// point in a cell it owns, is an owned particle or a ghost on that rank.
//
// build() decides the exports and copies every particle field. After a scheme changes a field on the owned
// particles it calls update() to copy the new values to the ghosts (the MPI exchange, with non-blocking sends and
// receives straight into the ghost entries), or update_positions() for positions, which adds each copy's shift.
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "core/communicator.hpp"
#include "core/error.hpp"
#include "core/vec.hpp"
#include "decomposition/decomposition.hpp"
#include "particles/particles.hpp"

namespace isph {

template <int Dim>
class Halo {
 public:
  /// Drop the ghosts of `p` and build them anew for the present owned particles (collective). Owned positions must
  /// already be wrapped into the domain along periodic axes; `table` is built for them.
  void build(Particles<Dim>& p, const Decomposition<Dim>& d, const OwnerTable<Dim>& table);

  /// Copy the owned values of a per-particle array to its ghost entries, resizing it to owned + ghosts first
  /// (collective).
  template <class T>
  void update(std::vector<T>& field, std::size_t n_owned) const {
    // Ghost values travel as bytes: numbers and fixed-size Eigen vectors (which own no memory) qualify.
    static_assert(std::is_trivially_destructible_v<T>, "ghost fields are copied as bytes");
    ISPH_VERIFY(field.size() >= n_owned,
                "a field of " << field.size() << " entries for " << n_owned << " owned particles");
    field.resize(n_owned + source_.size());
    T* ghost = field.data() + n_owned;
    for (std::size_t k = 0; k < self_index_.size(); ++k) ghost[self_start_ + k] = field[self_index_[k]];
    if (!has_peers()) return;
    buffer_.resize(send_index_.size() * sizeof(T));
    for (std::size_t k = 0; k < send_index_.size(); ++k)
      std::memcpy(buffer_.data() + k * sizeof(T), &field[send_index_[k]], sizeof(T));
    communicate(reinterpret_cast<char*>(ghost), sizeof(T));
  }

  /// The same for positions: each ghost is its source's position plus the copy's periodic shift.
  void update_positions(std::vector<Vec<Dim>>& position, std::size_t n_owned) const;

  /// Owned particle each ghost copies: its index on this rank for a periodic image of an own particle, -1 for a copy
  /// of a particle owned by another rank.
  const std::vector<std::int32_t>& source() const { return source_; }
  std::size_t n_ghost() const { return source_.size(); }
  /// Ghosts received from other ranks (the rest are periodic images of own particles).
  std::size_t n_remote() const { return source_.size() - self_index_.size(); }
  /// Particles this rank sends to other ranks at every update.
  std::size_t n_sent() const { return send_index_.size(); }
  /// Ranks this rank exchanges ghosts with.
  std::size_t n_peers() const { return peers_; }

 private:
  bool has_peers() const { return !send_rank_.empty() || !recv_rank_.empty(); }
  /// Send the packed buffer_ and receive into `ghost` (elements of `bytes` each).
  void communicate(char* ghost, std::size_t bytes) const;

  Communicator comm_;
  // Exports to other ranks, grouped by rank: send_index_[send_start_[k] .. send_start_[k+1]) go to send_rank_[k].
  std::vector<int> send_rank_;
  std::vector<std::size_t> send_start_{0};
  std::vector<std::int32_t> send_index_;
  std::vector<Vec<Dim>> send_shift_;
  // Imports from other ranks: recv_count_[k] ghosts from recv_rank_[k], starting at ghost recv_start_[k].
  std::vector<int> recv_rank_;
  std::vector<std::size_t> recv_start_, recv_count_;
  // Periodic images of own particles: ghosts self_start_ + k copy self_index_[k], shifted by self_shift_[k].
  std::size_t self_start_ = 0;
  std::vector<std::int32_t> self_index_;
  std::vector<Vec<Dim>> self_shift_;
  std::vector<std::int32_t> source_;
  std::size_t peers_ = 0;
  mutable std::vector<char> buffer_;
  // Scratch of build(), kept so that its storage is reused from one neighbour update to the next (allocated
  // afresh, its pages faulted in again at every update: 3% of a 2-rank step at 640k particles).
  struct Export {
    int rank;
    std::int32_t index;
    typename Decomposition<Dim>::Target target;
  };
  struct Scratch {
    std::vector<typename Decomposition<Dim>::Cell> cells;
    std::vector<std::int32_t> first, count;
    std::vector<typename Decomposition<Dim>::Target> pool;
    std::vector<Export> exports, sorted;
  } scratch_;
};

}  // namespace isph
