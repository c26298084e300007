#pragma once
// Cell-linked list (Hockney & Eastwood; Monaghan 1985 for SPH): the domain is cut into cubic cells at least one
// kernel support radius wide, particles are bucketed by a counting sort, and the neighbours of a particle are
// found in its own and the 3^Dim - 1 adjacent cells. Building costs O(N + n_cells).
//
// The sorted order (particles by cell, cells in row-major order with x fastest) is also the order in which
// particles are stored after a reorder, so that neighbour loops stream through memory and the PPE matrix is
// narrow-banded.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace isph {

template <int Dim>
class CellGrid {
 public:
  /// Bucket particles [0, n) of `positions` on the lattice of cells of `cell_size` from box.lo. Positions outside
  /// `box` fall in the nearest boundary cell, which keeps the search correct (distances are always checked) if
  /// slower. With `window`, only the cells from the lowest to the highest cell holding a particle are stored (a rank
  /// of a parallel run holds a small piece of a large domain); a particle falls in the same lattice cell either
  /// way, and cells are visited in the same relative order, so the neighbour lists are identical.
  void build(const Box<Dim>& box, double cell_size, const std::vector<Vec<Dim>>& positions, std::size_t n,
             bool window = false);

  std::int64_t n_cells() const { return static_cast<std::int64_t>(cell_start_.size()) - 1; }
  double cell_size() const { return cell_size_; }

  /// Integer cell coordinates of a point in the stored cells (clamped into them).
  std::array<int, Dim> cell_coords(const Vec<Dim>& x) const;
  std::int64_t cell_index(const std::array<int, Dim>& c) const;

  /// Particles sorted by cell: the particles of cell c are sorted()[cell_start(c) .. cell_start(c+1)).
  const std::vector<std::int32_t>& sorted() const { return sorted_; }
  std::int64_t cell_start(std::int64_t c) const { return cell_start_[c]; }

  /// Call f(j) for every particle j in the cells adjacent to (and including) the cell of point x.
  template <class F>
  void for_each_candidate(const Vec<Dim>& x, F&& f) const {
    const auto c = cell_coords(x);
    std::array<int, Dim> lo, hi;
    for (int d = 0; d < Dim; ++d) {
      lo[d] = c[d] > 0 ? c[d] - 1 : 0;
      hi[d] = c[d] + 1 < n_[d] ? c[d] + 1 : n_[d] - 1;
    }
    std::array<int, Dim> k = lo;
    while (true) {
      const std::int64_t cell = cell_index(k);
      for (std::int64_t s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) f(sorted_[s]);
      int d = 0;
      while (d < Dim && ++k[d] > hi[d]) {
        k[d] = lo[d];
        ++d;
      }
      if (d == Dim) break;
    }
  }

 private:
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  double cell_size_ = 1.0;
  double inv_cell_size_ = 1.0;
  std::array<int, Dim> n_{};          ///< stored cells per axis
  std::array<int, Dim> n_lattice_{};  ///< cells per axis of the whole box
  std::array<int, Dim> offset_{};     ///< lattice coordinates of the first stored cell
  std::vector<std::int64_t> cell_start_;
  std::vector<std::int32_t> sorted_;
  std::vector<std::int64_t> cell_of_;
};

}  // namespace isph
