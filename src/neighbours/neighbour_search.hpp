#pragma once
// The neighbour data of a particle set and the rule that rebuilds it every step: periodic ghosts (Halo), the
// cell grid (CellGrid) and the neighbour list (NeighbourList), with a periodic reorder of the owned particles by
// cell for memory locality.
//
//   update(particles, step):  drop ghosts -> [every reorder_interval steps: sort owned particles by cell]
//                             -> rebuild ghosts -> bucket owned + ghosts -> neighbour rows of the owned particles
//
// Owned particles are [0, n_owned()), ghosts after them (particles/particles.hpp); only owned particles get a
// neighbour row, and their neighbours may be owned or ghosts.
#include <array>
#include <cstdint>

#include "core/vec.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/halo.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"

namespace isph {

template <int Dim>
class NeighbourSearch {
 public:
  /// `domain` and `periodic` give the periodic axes and their periods; `radius` is the kernel support radius;
  /// `reorder_interval` the steps between reorders by cell (0: never).
  NeighbourSearch(const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius, int reorder_interval);

  /// Rebuild ghosts, the cell grid and the neighbour lists for the current positions; at steps that are a
  /// multiple of the reorder interval, first reorder the owned particles by cell.
  void update(Particles<Dim>& particles, std::int64_t step);

  const NeighbourList& list() const { return list_; }
  const Halo<Dim>& halo() const { return halo_; }
  const CellGrid<Dim>& grid() const { return grid_; }
  /// Reorders so far: the PPE row order changes with each.
  std::int64_t reorder_count() const { return reorder_count_; }

 private:
  /// The box the grid covers: the domain, widened by one support across periodic faces (where ghosts lie).
  Box<Dim> grid_box() const;

  Box<Dim> domain_;
  std::array<bool, Dim> periodic_;
  double radius_;
  int reorder_interval_;
  std::int64_t reorder_count_ = 0;
  CellGrid<Dim> grid_;
  NeighbourList list_;
  Halo<Dim> halo_;
};

}  // namespace isph
