#include "neighbours/neighbour_search.hpp"

namespace isph {

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius,
                                      int reorder_interval)
    : domain_(domain), periodic_(periodic), radius_(radius), reorder_interval_(reorder_interval) {}

template <int Dim>
Box<Dim> NeighbourSearch<Dim>::grid_box() const {
  Box<Dim> b = domain_;
  for (int d = 0; d < Dim; ++d)
    if (periodic_[d]) {
      b.lo[d] -= radius_;
      b.hi[d] += radius_;
    }
  return b;
}

template <int Dim>
void NeighbourSearch<Dim>::update(Particles<Dim>& particles, std::int64_t step) {
  particles.remove_ghosts();
  if (reorder_interval_ > 0 && step % reorder_interval_ == 0) {
    // Sorting by cell (row-major) makes every neighbour loop stream through memory and keeps the PPE matrix
    // narrow-banded; a counting sort is O(N).
    grid_.build(grid_box(), radius_, particles.position, particles.size());
    particles.permute(grid_.sorted());
    ++reorder_count_;
  }
  halo_.build(particles, domain_, periodic_, radius_);
  grid_.build(grid_box(), radius_, particles.position, particles.size());
  build_neighbour_list(grid_, particles.position, particles.n_owned(), radius_, list_);
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

}  // namespace isph
