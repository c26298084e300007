#include "neighbours/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

namespace isph {

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius,
                                      int reorder_interval, Communicator comm, PartitionOptions partition)
    : domain_(domain),
      periodic_(periodic),
      radius_(radius),
      reorder_interval_(reorder_interval),
      decomposition_(domain, periodic, radius, comm, partition) {}

template <int Dim>
Box<Dim> NeighbourSearch<Dim>::grid_box() const {
  Box<Dim> b = domain_;
  for (int d = 0; d < Dim; ++d)
    if (periodic_[d]) {
      // Ghosts lie at most one partition cell beyond a periodic face (OwnerTable::targets).
      const double depth = decomposition_.cell_size(d);
      b.lo[d] -= depth;
      b.hi[d] += depth;
    }
  return b;
}

template <int Dim>
void NeighbourSearch<Dim>::wrap_periodic(Particles<Dim>& p) const {
  for (int d = 0; d < Dim; ++d) {
    if (!periodic_[d]) continue;
    const double lo = domain_.lo[d], hi = domain_.hi[d], period = hi - lo;
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      double& x = p.position[i][d];
      if (x < lo || x >= hi) x -= period * std::floor((x - lo) / period);
      // Round-off can leave x = hi (e.g. x = lo - 1e-17): that is lo.
      if (x >= hi) x = lo;
    }
  }
}

template <int Dim>
void NeighbourSearch<Dim>::distribute(Particles<Dim>& particles) {
  particles.remove_ghosts();
  wrap_periodic(particles);
  decomposition_.distribute_replicated(particles);
  weights_.clear();
  ++reorder_count_;
}

template <int Dim>
void NeighbourSearch<Dim>::migrate(Particles<Dim>& particles) {
  // The weights from the last neighbour list, while they still describe these particles (a deletion of particles
  // that left the domain compacts them: then by kind alone).
  std::vector<double> w = weights_.size() == particles.n_owned() ? weights_ : decomposition_.kind_weights(particles);
  const double imbalance = decomposition_.imbalance(w);
  ++stats_.checks;
  stats_.imbalance_sum += imbalance;
  stats_.imbalance_max = std::max(stats_.imbalance_max, imbalance);
  stats_.imbalance_last = imbalance;
  if (imbalance > decomposition_.options().rebalance_threshold) {
    stats_.migrated += decomposition_.rebalance(particles, std::move(w));
    ++stats_.rebalances;
  } else {
    stats_.migrated += decomposition_.migrate(particles);
  }
}

template <int Dim>
void NeighbourSearch<Dim>::update(Particles<Dim>& particles, std::int64_t step) {
  particles.remove_ghosts();
  wrap_periodic(particles);
  bool reorder = reorder_interval_ > 0 && step >= 0 && step % reorder_interval_ == 0;
  owners_.build(decomposition_, particles);
  if (decomposition_.n_ranks() > 1 && (reorder || decomposition_.has_far_strays(particles, owners_))) {
    migrate(particles);
    owners_.build(decomposition_, particles);
    reorder = true;  // the order changed anyway: restore locality
  }
  if (reorder) {
    // Sorting by cell (row-major) makes every neighbour loop stream through memory and keeps the PPE matrix
    // narrow-banded; a counting sort is O(N).
    grid_.build(grid_box(), radius_, particles.position, particles.size(), /*window=*/true);
    particles.permute(grid_.sorted());
    ++reorder_count_;
  }
  halo_.build(particles, decomposition_, owners_);
  grid_.build(grid_box(), radius_, particles.position, particles.size(), /*window=*/true);
  build_neighbour_list(grid_, particles.position, particles.n_owned(), radius_, list_);

  const std::size_t n = particles.n_owned();
  weights_.resize(n);
  const double wall = decomposition_.options().wall_weight;
  for (std::size_t i = 0; i < n; ++i)
    weights_[i] = (is_wall(particles.kind[i]) ? wall : 1.0) * static_cast<double>(1 + list_.count(i));
  ++stats_.updates;
  stats_.remote_ghosts += static_cast<std::int64_t>(halo_.n_remote());
  stats_.sent += static_cast<std::int64_t>(halo_.n_sent());
  stats_.max_remote_ghosts = std::max(stats_.max_remote_ghosts, static_cast<std::int64_t>(halo_.n_remote()));
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

}  // namespace isph
