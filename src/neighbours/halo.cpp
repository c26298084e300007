#include "neighbours/halo.hpp"

#include <cmath>

namespace isph {

template <int Dim>
void Halo<Dim>::build(Particles<Dim>& p, const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius) {
  p.remove_ghosts();
  source_.clear();
  const std::size_t n_owned = p.n_owned();
  for (int d = 0; d < Dim; ++d) {
    if (!periodic[d]) continue;
    const double lo = domain.lo[d], hi = domain.hi[d], period = hi - lo;
    // A particle that left through one face re-enters through the other.
    for (std::size_t i = 0; i < n_owned; ++i) {
      double& x = p.position[i][d];
      if (x < lo || x >= hi) x -= period * std::floor((x - lo) / period);
    }
  }
  for (int d = 0; d < Dim; ++d) {
    if (!periodic[d]) continue;
    const double lo = domain.lo[d], hi = domain.hi[d], period = hi - lo;
    // Images of owned particles and of the ghosts made for earlier axes (which gives the corner images).
    const std::size_t n_now = p.size();
    for (std::size_t i = 0; i < n_now; ++i) {
      const double x = p.position[i][d];
      const std::int32_t src = i < n_owned ? static_cast<std::int32_t>(i) : source_[i - n_owned];
      for (double shift : {period, -period}) {
        if ((shift > 0 && x < lo + radius) || (shift < 0 && x >= hi - radius)) {
          Vec<Dim> y = p.position[i];
          y[d] += shift;
          p.add_ghost(src, y);
          source_.push_back(src);
        }
      }
    }
  }
}

template class Halo<2>;
template class Halo<3>;

}  // namespace isph
