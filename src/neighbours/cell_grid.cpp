#include "neighbours/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "core/error.hpp"

namespace isph {

template <int Dim>
void CellGrid<Dim>::build(const Box<Dim>& box, double cell_size, const std::vector<Vec<Dim>>& positions,
                          std::size_t n) {
  ISPH_VERIFY(cell_size > 0.0, "cell size " << cell_size);
  origin_ = box.lo;
  cell_size_ = cell_size;
  inv_cell_size_ = 1.0 / cell_size;
  std::int64_t total = 1;
  for (int d = 0; d < Dim; ++d) {
    const double cells = std::floor((box.hi[d] - box.lo[d]) * inv_cell_size_) + 1.0;
    // build_scene refuses a domain whose cells do not fit (check_grid_memory); past that, a count that does not fit
    // in an int is a bug, not an input.
    ISPH_VERIFY(cells <= static_cast<double>(std::numeric_limits<int>::max()),
                "cells along axis " << d << ": " << cells);
    n_[d] = static_cast<int>(std::max(1.0, cells));
    total *= n_[d];
  }

  // Counting sort by cell index.
  cell_of_.resize(n);
  cell_start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = cell_index(cell_coords(positions[i]));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::int64_t c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  std::vector<std::int64_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = static_cast<std::int32_t>(i);
}

template <int Dim>
std::array<int, Dim> CellGrid<Dim>::cell_coords(const Vec<Dim>& x) const {
  std::array<int, Dim> c;
  for (int d = 0; d < Dim; ++d) {
    const double s = (x[d] - origin_[d]) * inv_cell_size_;
    // Clamp before the conversion to int so that far-away or non-finite positions cannot overflow.
    const double clamped = std::isfinite(s) ? std::clamp(s, 0.0, static_cast<double>(n_[d] - 1)) : 0.0;
    c[d] = static_cast<int>(clamped);
  }
  return c;
}

template <int Dim>
std::int64_t CellGrid<Dim>::cell_index(const std::array<int, Dim>& c) const {
  std::int64_t index = c[Dim - 1];
  for (int d = Dim - 2; d >= 0; --d) index = index * n_[d] + c[d];
  return index;
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace isph
