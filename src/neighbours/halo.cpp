#include "neighbours/halo.hpp"

#include <algorithm>
#include <limits>

#include "core/sparse_exchange.hpp"

namespace isph {

namespace {

/// Tag of ghost messages (migration uses its own).
constexpr int halo_tag = 7301;

}  // namespace

template <int Dim>
void Halo<Dim>::build(Particles<Dim>& p, const Decomposition<Dim>& d, const OwnerTable<Dim>& table) {
  using Cell = typename Decomposition<Dim>::Cell;
  p.remove_ghosts();
  comm_ = d.comm();
  const int me = comm_.rank(), n_ranks = comm_.size();
  const std::size_t n = p.n_owned();
  send_rank_.clear();
  send_start_.assign(1, 0);
  send_index_.clear();
  send_shift_.clear();
  recv_rank_.clear();
  recv_start_.clear();
  recv_count_.clear();
  self_index_.clear();
  self_shift_.clear();
  source_.clear();
  peers_ = 0;

  // The targets of each particle, computed once per distinct partition cell (they depend only on the cell): a table
  // of the cells over the bounding box of the particles' cells.
  std::vector<Export>& exports = scratch_.exports;
  exports.clear();
  if (n > 0 && table.active()) {
    std::vector<Cell>& cells = scratch_.cells;
    cells.resize(n);
    Cell lo, hi;
    lo.fill(std::numeric_limits<int>::max());
    hi.fill(std::numeric_limits<int>::min());
    for (std::size_t i = 0; i < n; ++i) {
      cells[i] = d.cell_of(p.position[i]);
      for (int a = 0; a < Dim; ++a) {
        lo[a] = std::min(lo[a], cells[i][a]);
        hi[a] = std::max(hi[a], cells[i][a]);
      }
    }
    std::size_t volume = 1;
    for (int a = 0; a < Dim; ++a) volume *= static_cast<std::size_t>(hi[a] - lo[a] + 1);
    std::vector<std::int32_t>& first = scratch_.first;
    std::vector<std::int32_t>& count = scratch_.count;
    auto& pool = scratch_.pool;
    first.assign(volume, -1);
    count.assign(volume, 0);
    pool.clear();
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t cell = 0;
      for (int a = Dim - 1; a >= 0; --a) cell = cell * (hi[a] - lo[a] + 1) + (cells[i][a] - lo[a]);
      if (first[cell] < 0) {
        first[cell] = static_cast<std::int32_t>(pool.size());
        table.targets(cells[i], pool);
        count[cell] = static_cast<std::int32_t>(pool.size()) - first[cell];
      }
      for (std::int32_t k = first[cell]; k < first[cell] + count[cell]; ++k)
        exports.push_back({pool[k].rank, static_cast<std::int32_t>(i), pool[k]});
    }
  }
  // Group by destination rank, keeping particle order within each (a stable counting sort).
  std::vector<std::size_t> per_rank(n_ranks + 1, 0);
  for (const Export& e : exports) ++per_rank[e.rank + 1];
  for (int q = 0; q < n_ranks; ++q) per_rank[q + 1] += per_rank[q];
  std::vector<Export>& sorted = scratch_.sorted;
  sorted.resize(exports.size());
  {
    std::vector<std::size_t> fill(per_rank.begin(), per_rank.end() - 1);
    for (const Export& e : exports) sorted[fill[e.rank]++] = e;
  }
  SparsePattern sends;
  for (int q = 0; q < n_ranks; ++q) {
    const std::size_t count = per_rank[q + 1] - per_rank[q];
    if (count == 0) continue;
    for (std::size_t k = per_rank[q]; k < per_rank[q + 1]; ++k) {
      const Vec<Dim> shift = d.shift(sorted[k].target.periods);
      if (q == me) {
        self_index_.push_back(sorted[k].index);
        self_shift_.push_back(shift);
      } else {
        send_index_.push_back(sorted[k].index);
        send_shift_.push_back(shift);
      }
    }
    if (q != me) {
      send_rank_.push_back(q);
      send_start_.push_back(send_index_.size());
      sends.ranks.push_back(q);
      sends.counts.push_back(static_cast<std::int64_t>(count));
    }
  }
  const SparsePattern receives = n_ranks > 1 ? transpose_pattern(comm_, sends) : SparsePattern{};

  // Ghost layout: sources in rank order, own images at this rank's place.
  std::size_t at = 0;
  bool self_placed = false;
  for (std::size_t k = 0; k <= receives.ranks.size(); ++k) {
    const bool more = k < receives.ranks.size();
    if (!self_placed && (!more || receives.ranks[k] > me)) {
      self_start_ = at;
      at += self_index_.size();
      for (const std::int32_t i : self_index_) source_.push_back(i);
      self_placed = true;
    }
    if (!more) break;
    recv_rank_.push_back(receives.ranks[k]);
    recv_start_.push_back(at);
    recv_count_.push_back(static_cast<std::size_t>(receives.counts[k]));
    at += recv_count_.back();
    source_.insert(source_.end(), recv_count_.back(), -1);
  }
  {
    std::vector<int> peers(send_rank_);
    peers.insert(peers.end(), recv_rank_.begin(), recv_rank_.end());
    std::sort(peers.begin(), peers.end());
    peers_ = static_cast<std::size_t>(std::unique(peers.begin(), peers.end()) - peers.begin());
  }

  // Copy every field, positions with their shifts.
  p.resize_ghosts(source_.size());
  p.for_each_field([&](const char*, FrameRole, auto& field) {
    if (static_cast<const void*>(&field) == static_cast<const void*>(&p.position)) return;
    update(field, n);
  });
  update_positions(p.position, n);
}

template <int Dim>
void Halo<Dim>::update_positions(std::vector<Vec<Dim>>& position, std::size_t n_owned) const {
  ISPH_VERIFY(position.size() >= n_owned, position.size() << " positions for " << n_owned << " owned particles");
  position.resize(n_owned + source_.size());
  Vec<Dim>* ghost = position.data() + n_owned;
  for (std::size_t k = 0; k < self_index_.size(); ++k)
    ghost[self_start_ + k] = position[self_index_[k]] + self_shift_[k];
  if (!has_peers()) return;
  constexpr std::size_t bytes = sizeof(Vec<Dim>);
  buffer_.resize(send_index_.size() * bytes);
  for (std::size_t k = 0; k < send_index_.size(); ++k) {
    const Vec<Dim> x = position[send_index_[k]] + send_shift_[k];
    std::memcpy(buffer_.data() + k * bytes, &x, bytes);
  }
  communicate(reinterpret_cast<char*>(ghost), bytes);
}

template <int Dim>
void Halo<Dim>::communicate(char* ghost, std::size_t bytes) const {
  std::vector<Message> sends, receives;
  sends.reserve(send_rank_.size());
  receives.reserve(recv_rank_.size());
  for (std::size_t k = 0; k < send_rank_.size(); ++k)
    sends.push_back(
        {send_rank_[k], buffer_.data() + send_start_[k] * bytes, (send_start_[k + 1] - send_start_[k]) * bytes});
  for (std::size_t k = 0; k < recv_rank_.size(); ++k)
    receives.push_back({recv_rank_[k], ghost + recv_start_[k] * bytes, recv_count_[k] * bytes});
  exchange(comm_, halo_tag, sends, receives);
}

template class Halo<2>;
template class Halo<3>;

}  // namespace isph
