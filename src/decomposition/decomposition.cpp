#include "decomposition/decomposition.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "core/sparse_exchange.hpp"
#include "decomposition/space_filling_curve.hpp"

namespace isph {

namespace {

/// Tag of migration messages (halo.cpp uses its own).
constexpr int migration_tag = 7302;

/// floor(a / b) for b > 0.
int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

PartitionOptions partition_options_from_petsc() {
  PartitionOptions o;
  PetscBool set = PETSC_FALSE;
  PetscReal value = 0.0;
  ISPH_PETSC(PetscOptionsGetReal(nullptr, nullptr, "-isph_rebalance_threshold", &value, &set));
  if (set) {
    if (!(value >= 1.0))
      throw InputError("-isph_rebalance_threshold " + std::to_string(value) +
                       ": the imbalance is at least 1, so the threshold must be >= 1");
    o.rebalance_threshold = value;
  }
  ISPH_PETSC(PetscOptionsGetReal(nullptr, nullptr, "-isph_partition_wall_weight", &value, &set));
  if (set) {
    if (!(value > 0.0 && value <= 1e3))
      throw InputError("-isph_partition_wall_weight " + std::to_string(value) + ": expected a value in (0, 1000]");
    o.wall_weight = value;
  }
  return o;
}

template <int Dim>
Decomposition<Dim>::Decomposition(const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius,
                                  Communicator comm, PartitionOptions options)
    : comm_(comm), options_(options), origin_(domain.lo), period_(domain.extent()), periodic_(periodic) {
  ISPH_VERIFY(radius > 0.0, "support radius " << radius);
  int largest = 1;
  for (int d = 0; d < Dim; ++d) {
    any_periodic_ |= periodic[d];
    const double extent = period_[d];
    if (periodic[d]) {
      // Whole cells per period, each at least one support wide.
      n_cells_[d] = std::max(1, static_cast<int>(std::floor(extent / radius)));
      cell_size_[d] = extent / n_cells_[d];
    } else {
      // As CellGrid: cells of one support from the lower face, the last one covering the upper face.
      n_cells_[d] = std::max(1, static_cast<int>(std::floor(extent / radius)) + 1);
      cell_size_[d] = radius;
    }
    inv_cell_size_[d] = 1.0 / cell_size_[d];
    largest = std::max(largest, n_cells_[d]);
  }
  while ((1 << bits_) < largest) ++bits_;
  if (Dim * bits_ > 63)
    throw InputError("the domain is " + std::to_string(largest) +
                     " kernel supports long: too many cells for a 64-bit space-filling-curve key");
  key_end_ = std::uint64_t{1} << (Dim * bits_);
  const int p = comm_.size();
  splitters_.resize(p + 1);
  for (int q = 0; q <= p; ++q) splitters_[q] = static_cast<std::uint64_t>(static_cast<long double>(key_end_) * q / p);
}

template <int Dim>
Vec<Dim> Decomposition<Dim>::shift(const std::array<std::int8_t, Dim>& periods) const {
  Vec<Dim> s;
  for (int d = 0; d < Dim; ++d) s[d] = periods[d] * period_[d];
  return s;
}

template <int Dim>
typename Decomposition<Dim>::Cell Decomposition<Dim>::cell_of(const Vec<Dim>& x) const {
  Cell c;
  for (int d = 0; d < Dim; ++d) {
    const double s = (x[d] - origin_[d]) * inv_cell_size_[d];
    // Clamped before the conversion, so that far-away or non-finite positions cannot overflow (as CellGrid).
    const double clamped = std::isfinite(s) ? std::clamp(s, 0.0, static_cast<double>(n_cells_[d] - 1)) : 0.0;
    c[d] = static_cast<int>(clamped);
  }
  return c;
}

template <int Dim>
std::uint64_t Decomposition<Dim>::key_of(const Cell& c) const {
  std::array<std::uint32_t, Dim> u;
  for (int d = 0; d < Dim; ++d) u[d] = static_cast<std::uint32_t>(c[d]);
  return hilbert_index<Dim>(u, bits_);
}

template <int Dim>
int Decomposition<Dim>::owner_of_key(std::uint64_t key) const {
  // The last rank whose range starts at or before the key; empty ranges (equal splitters) are skipped.
  const auto it = std::upper_bound(splitters_.begin(), splitters_.end(), key);
  const int r = static_cast<int>(it - splitters_.begin()) - 1;
  return std::clamp(r, 0, comm_.size() - 1);
}

template <int Dim>
void Decomposition<Dim>::set_splitters(const std::vector<std::uint64_t>& s) {
  ISPH_VERIFY(s.size() == splitters_.size(), s.size() << " splitters for " << comm_.size() << " ranks");
  for (std::size_t q = 1; q < s.size(); ++q) ISPH_VERIFY(s[q - 1] <= s[q], "splitters out of order at " << q);
  splitters_ = s;
  splitters_.front() = 0;
  splitters_.back() = key_end_;
}

template <int Dim>
std::vector<double> Decomposition<Dim>::kind_weights(const Particles<Dim>& p) const {
  std::vector<double> w(p.n_owned());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = is_wall(p.kind[i]) ? options_.wall_weight : 1.0;
  return w;
}

template <int Dim>
void Decomposition<Dim>::weighted_keys(const Particles<Dim>& p, const std::vector<double>& weight,
                                       std::vector<std::uint64_t>& keys, std::vector<double>& w) const {
  const std::size_t n = p.n_owned();
  std::vector<std::pair<std::uint64_t, double>> kw(n);
  for (std::size_t i = 0; i < n; ++i) kw[i] = {key_of(cell_of(p.position[i])), weight[i]};
  std::sort(kw.begin(), kw.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  keys.clear();
  w.clear();
  for (const auto& [k, wi] : kw) {
    if (keys.empty() || keys.back() != k) {
      keys.push_back(k);
      w.push_back(0.0);
    }
    w.back() += wi;
  }
}

template <int Dim>
std::vector<std::uint64_t> Decomposition<Dim>::splitter_candidates(const std::vector<std::uint64_t>& keys,
                                                                   const std::vector<double>& w, double prefix,
                                                                   double total) const {
  const int p = comm_.size();
  std::vector<std::uint64_t> candidate(p + 1, key_end_);
  if (!(total > 0.0)) return candidate;
  // A cell goes to the rank whose share of the total weight holds the middle of the cell's weight; the
  // assignment is non-decreasing along the curve, so each rank gets one contiguous range, and s_q is the first key
  // assigned to a rank >= q.
  double start = prefix;
  int next = 1;  // the smallest q whose candidate is not yet set
  for (std::size_t k = 0; k < keys.size() && next < p; ++k) {
    const double middle = start + 0.5 * w[k];
    const int assigned = std::min(p - 1, static_cast<int>(std::floor(middle / total * p)));
    while (next <= assigned) candidate[next++] = keys[k];
    start += w[k];
  }
  return candidate;
}

template <int Dim>
void Decomposition<Dim>::distribute_replicated(Particles<Dim>& p) {
  if (comm_.size() == 1) return;
  ISPH_VERIFY(p.n_ghost() == 0, "distribute_replicated with " << p.n_ghost() << " ghosts");
  // Every rank holds the same particles, so every rank computes the same splitters, without communication.
  std::vector<std::uint64_t> keys;
  std::vector<double> w;
  weighted_keys(p, kind_weights(p), keys, w);
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  std::vector<std::uint64_t> s = splitter_candidates(keys, w, 0.0, total);
  s.front() = 0;
  set_splitters(s);
  std::vector<char> keep(p.n_owned());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = owns(p.position[i]);
  p.compact(keep);
}

template <int Dim>
std::int64_t Decomposition<Dim>::migrate(Particles<Dim>& p, std::vector<double>* carried) {
  ISPH_VERIFY(p.n_ghost() == 0, "migrate with " << p.n_ghost() << " ghosts");
  const std::size_t n = p.n_owned();
  if (carried) ISPH_VERIFY(carried->size() == n, carried->size() << " carried values for " << n << " particles");
  if (comm_.size() == 1) return 0;
  const int me = comm_.rank(), n_ranks = comm_.size();

  // Destination of every particle, and the leaving ones grouped by destination (in particle order).
  std::vector<int> dest(n);
  std::vector<std::int64_t> per_rank(n_ranks, 0);
  for (std::size_t i = 0; i < n; ++i) {
    dest[i] = owner(p.position[i]);
    ++per_rank[dest[i]];
  }
  SparsePattern sends;
  std::vector<std::int64_t> first(n_ranks + 1, 0);
  for (int q = 0; q < n_ranks; ++q) {
    const std::int64_t leaving = q == me ? 0 : per_rank[q];
    first[q + 1] = first[q] + leaving;
    if (leaving > 0) {
      sends.ranks.push_back(q);
      sends.counts.push_back(leaving);
    }
  }
  std::vector<std::int32_t> leaving(first[n_ranks]);
  {
    std::vector<std::int64_t> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (dest[i] != me) leaving[fill[dest[i]]++] = static_cast<std::int32_t>(i);
  }
  const SparsePattern receives = transpose_pattern(comm_, sends);

  // One message per peer: the fields one after the other (for_each_field order), then the carried values.
  std::size_t record = carried ? sizeof(double) : 0;
  p.for_each_field([&record](const char*, FrameRole, auto& field) {
    record += sizeof(typename std::decay_t<decltype(field)>::value_type);
  });
  std::vector<char> out(leaving.size() * record);
  std::vector<Message> send_messages, receive_messages;
  for (std::size_t k = 0; k < sends.ranks.size(); ++k) {
    const int q = sends.ranks[k];
    const std::size_t begin = first[q], count = first[q + 1] - first[q];
    char* at = out.data() + begin * record;
    send_messages.push_back({q, at, count * record});
    p.for_each_field([&](const char*, FrameRole, auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      for (std::size_t m = 0; m < count; ++m, at += sizeof(T)) std::memcpy(at, &field[leaving[begin + m]], sizeof(T));
    });
    if (carried)
      for (std::size_t m = 0; m < count; ++m, at += sizeof(double))
        std::memcpy(at, &(*carried)[leaving[begin + m]], sizeof(double));
  }
  std::int64_t n_in = 0;
  for (const std::int64_t c : receives.counts) n_in += c;
  std::vector<char> in(static_cast<std::size_t>(n_in) * record);
  {
    char* at = in.data();
    for (std::size_t k = 0; k < receives.ranks.size(); ++k) {
      const std::size_t bytes = static_cast<std::size_t>(receives.counts[k]) * record;
      receive_messages.push_back({receives.ranks[k], at, bytes});
      at += bytes;
    }
  }
  exchange(comm_, migration_tag, send_messages, receive_messages);

  // Keep the staying particles in order, then append the arrivals by source rank.
  std::vector<char> keep(n);
  for (std::size_t i = 0; i < n; ++i) keep[i] = dest[i] == me;
  p.compact(keep);
  if (carried) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) (*carried)[w++] = (*carried)[i];
    carried->resize(w);
  }
  const std::size_t base = p.n_owned();
  p.append_owned(static_cast<std::size_t>(n_in));
  if (carried) carried->resize(base + n_in);
  const char* at = in.data();
  std::size_t offset = base;
  for (std::size_t k = 0; k < receives.ranks.size(); ++k) {
    const auto count = static_cast<std::size_t>(receives.counts[k]);
    p.for_each_field([&](const char*, FrameRole, auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      for (std::size_t m = 0; m < count; ++m, at += sizeof(T))
        std::memcpy(static_cast<void*>(&field[offset + m]), at, sizeof(T));
    });
    if (carried)
      for (std::size_t m = 0; m < count; ++m, at += sizeof(double))
        std::memcpy(&(*carried)[offset + m], at, sizeof(double));
    offset += count;
  }
  return comm_.sum(static_cast<std::int64_t>(leaving.size()));
}

template <int Dim>
std::int64_t Decomposition<Dim>::rebalance(Particles<Dim>& p, std::vector<double> weight) {
  if (comm_.size() == 1) return 0;
  // First every particle to its present owner, so that the ranks hold consecutive pieces of the curve and a
  // rank's local order along the curve is a piece of the global order.
  std::int64_t moved = migrate(p, &weight);
  std::vector<std::uint64_t> keys;
  std::vector<double> w;
  weighted_keys(p, weight, keys, w);
  const double local = std::accumulate(w.begin(), w.end(), 0.0);
  double prefix = 0.0;
  MPI_Exscan(&local, &prefix, 1, MPI_DOUBLE, MPI_SUM, comm_.comm());
  if (comm_.rank() == 0) prefix = 0.0;  // MPI_Exscan leaves rank 0's result undefined
  const double total = comm_.sum(local);
  std::vector<std::uint64_t> s = splitter_candidates(keys, w, prefix, total);
  MPI_Allreduce(MPI_IN_PLACE, s.data(), static_cast<int>(s.size()), MPI_UINT64_T, MPI_MIN, comm_.comm());
  s.front() = 0;
  set_splitters(s);
  return moved + migrate(p);
}

template <int Dim>
double Decomposition<Dim>::imbalance(const std::vector<double>& weight) const {
  const double local = std::accumulate(weight.begin(), weight.end(), 0.0);
  const double total = comm_.sum(local), largest = comm_.max(local);
  return total > 0.0 ? largest * comm_.size() / total : 1.0;
}

template <int Dim>
bool Decomposition<Dim>::has_far_strays(const Particles<Dim>& p, const OwnerTable<Dim>& table) const {
  if (comm_.size() == 1) return false;
  bool far = false;
  for (std::size_t i = 0; i < p.n_owned() && !far; ++i) {
    const Cell c = cell_of(p.position[i]);
    if (table.own(c)) continue;  // in an own cell: the common case
    far = !table.near_own(c);
  }
  return comm_.any(far);
}

template <int Dim>
std::size_t OwnerTable<Dim>::index(const Cell& c, int widen) const {
  std::size_t k = 0;
  for (int a = Dim - 1; a >= 0; --a)
    k = k * static_cast<std::size_t>(hi_[a] - lo_[a] + 1 + 2 * widen) + static_cast<std::size_t>(c[a] - lo_[a] + widen);
  return k;
}

template <int Dim>
void OwnerTable<Dim>::build(const Decomposition<Dim>& d, const Particles<Dim>& p) {
  d_ = &d;
  active_ = d.n_ranks() > 1 || d.has_periodic_axes();
  ranks_.clear();
  near_.clear();
  me_ = -1;
  if (!active_ || p.n_owned() == 0) return;
  const std::size_t n = p.n_owned();
  cells_.resize(n);
  lo_.fill(std::numeric_limits<int>::max());
  hi_.fill(std::numeric_limits<int>::min());
  for (std::size_t i = 0; i < n; ++i) {
    cells_[i] = d.cell_of(p.position[i]);
    for (int a = 0; a < Dim; ++a) {
      lo_[a] = std::min(lo_[a], cells_[i][a]);
      hi_[a] = std::max(hi_[a], cells_[i][a]);
    }
  }
  std::size_t volume0 = 1, volume1 = 1, volume2 = 1;
  for (int a = 0; a < Dim; ++a) {
    const auto extent = static_cast<std::size_t>(hi_[a] - lo_[a] + 1);
    volume0 *= extent;
    volume1 *= extent + 2;
    volume2 *= extent + 4;
  }
  // The occupied cells, each once. The box of a rank's cells can be far larger than the cells themselves (a rank
  // whose share includes a tank's walls spans the whole tank: at 640k particles on 2 ranks, 36 ms per update when
  // every cell of the box was tabulated), so only what near() and targets() read of the occupied cells is computed.
  own_.assign(volume0, 0);  // first as "occupied"; the owner test below overwrites it
  occupied_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    char& seen = own_[index(cells_[i], 0)];
    if (!seen) occupied_.push_back(cells_[i]);
    seen = 1;
  }
  // The owner (as an index into ranks_) of every cell within two cells of an occupied one, each computed once:
  // -1 where no cell exists (beyond a non-periodic face); across a periodic face, the owner of the wrapped cell.
  constexpr int unknown = -2;
  owner_bit_.assign(volume2, unknown);
  const auto owner_bit = [&](const Cell& v) {
    int& bit = owner_bit_[index(v, 2)];
    if (bit != unknown) return bit;
    Cell w = v;
    bool exists = true;
    for (int a = 0; a < Dim; ++a) {
      if (d.periodic(a)) {
        w[a] -= floor_div(w[a], d.n_cells(a)) * d.n_cells(a);
      } else {
        exists &= w[a] >= 0 && w[a] < d.n_cells(a);
      }
    }
    bit = -1;
    if (exists) {
      const int r = d.owner_of_cell(w);
      auto it = std::find(ranks_.begin(), ranks_.end(), r);
      if (it == ranks_.end()) {
        ranks_.push_back(r);
        it = ranks_.end() - 1;
      }
      bit = static_cast<int>(it - ranks_.begin());
    }
    return bit;
  };
  // Visit the (2 reach + 1)^Dim cells around c.
  const auto around = [](const Cell& c, int reach, auto&& visit) {
    std::array<int, Dim> o;
    o.fill(-reach);
    while (true) {
      Cell v;
      for (int a = 0; a < Dim; ++a) v[a] = c[a] + o[a];
      visit(v);
      int a = 0;
      while (a < Dim && ++o[a] > reach) o[a++] = -reach;
      if (a == Dim) break;
    }
  };
  for (const Cell& c : occupied_) around(c, 2, [&](const Cell& v) { owner_bit(v); });
  for (std::size_t k = 0; k < ranks_.size(); ++k)
    if (ranks_[k] == d.comm().rank()) me_ = static_cast<int>(k);
  for (const Cell& c : occupied_) own_[index(c, 0)] = me_ >= 0 && owner_bit(c) == me_;
  words_ = (ranks_.size() + 63) / 64;
  // near() of every cell within one cell of an occupied one: the owners of the 3^Dim cells around each.
  near_.assign(volume1 * words_, 0);
  near_done_.assign(volume1, 0);
  for (const Cell& c : occupied_)
    around(c, 1, [&](const Cell& u) {
      const std::size_t k = index(u, 1);
      if (near_done_[k]) return;
      near_done_[k] = 1;
      std::uint64_t* mask = near_.data() + k * words_;
      around(u, 1, [&](const Cell& v) {
        const int bit = owner_bit(v);
        if (bit >= 0) mask[bit / 64] |= std::uint64_t{1} << (bit % 64);
      });
    });
}

template <int Dim>
bool OwnerTable<Dim>::near_own(const Cell& c) const {
  if (!active_ || me_ < 0) return !active_;
  return (near_[index(c, 1) * words_ + me_ / 64] >> (me_ % 64)) & 1u;
}

template <int Dim>
void OwnerTable<Dim>::targets(const Cell& c, std::vector<Target>& out) const {
  if (!active_) return;
  const Decomposition<Dim>& d = *d_;
  // The masks of the adjacent cells, merged per periodic shift (at most 3 shifts per periodic axis).
  struct Shifted {
    std::array<std::int8_t, Dim> periods;
    std::vector<std::uint64_t> mask;
  };
  Shifted merged[27];
  int n_merged = 0;
  std::array<int, Dim> o;
  o.fill(-1);
  while (true) {
    Cell u;
    std::array<std::int8_t, Dim> periods{};
    bool exists = true;
    for (int a = 0; a < Dim; ++a) {
      u[a] = c[a] + o[a];
      if (d.periodic(a)) {
        // A cell reached past the upper face is an image of one near the lower face: the copy made for it lies
        // one period below the particle.
        periods[a] = static_cast<std::int8_t>(-floor_div(u[a], d.n_cells(a)));
      } else {
        exists &= u[a] >= 0 && u[a] < d.n_cells(a);
      }
    }
    if (exists) {
      const std::uint64_t* mask = near_.data() + index(u, 1) * words_;
      int m = 0;
      while (m < n_merged && merged[m].periods != periods) ++m;
      if (m == n_merged) {
        merged[n_merged].periods = periods;
        merged[n_merged++].mask.assign(words_, 0);
      }
      for (std::size_t w = 0; w < words_; ++w) merged[m].mask[w] |= mask[w];
    }
    int a = 0;
    while (a < Dim && ++o[a] > 1) o[a++] = -1;
    if (a == Dim) break;
  }
  for (int m = 0; m < n_merged; ++m) {
    bool unshifted = true;
    for (int a = 0; a < Dim; ++a) unshifted &= merged[m].periods[a] == 0;
    for (std::size_t k = 0; k < ranks_.size(); ++k) {
      if (!((merged[m].mask[k / 64] >> (k % 64)) & 1u)) continue;
      if (unshifted && static_cast<int>(k) == me_) continue;
      out.push_back({ranks_[k], merged[m].periods});
    }
  }
}

template class Decomposition<2>;
template class Decomposition<3>;
template class OwnerTable<2>;
template class OwnerTable<3>;

}  // namespace isph
