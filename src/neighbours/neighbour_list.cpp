#include "neighbours/neighbour_list.hpp"

namespace isph {

template <int Dim>
void build_neighbour_list(const CellGrid<Dim>& grid, const std::vector<Vec<Dim>>& positions, std::size_t n_query,
                          double radius, NeighbourList& list) {
  const double r2 = radius * radius;
  const auto n = static_cast<std::int64_t>(n_query);
  list.offset.assign(n_query + 1, 0);

  // Two passes (count, then fill) so that both run in parallel without locks; the distance test is cheap next
  // to the memory traffic.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec<Dim> xi = positions[i];
    std::int64_t c = 0;
    grid.for_each_candidate(xi, [&](std::int32_t j) { c += (j != i) && (xi - positions[j]).squaredNorm() < r2; });
    list.offset[i + 1] = c;
  }
  for (std::int64_t i = 0; i < n; ++i) list.offset[i + 1] += list.offset[i];
  list.index.resize(list.offset[n]);

#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec<Dim> xi = positions[i];
    std::int64_t w = list.offset[i];
    grid.for_each_candidate(xi, [&](std::int32_t j) {
      if (j != i && (xi - positions[j]).squaredNorm() < r2) list.index[w++] = j;
    });
  }
}

template void build_neighbour_list<2>(const CellGrid<2>&, const std::vector<Vec<2>>&, std::size_t, double,
                                      NeighbourList&);
template void build_neighbour_list<3>(const CellGrid<3>&, const std::vector<Vec<3>>&, std::size_t, double,
                                      NeighbourList&);

}  // namespace isph
