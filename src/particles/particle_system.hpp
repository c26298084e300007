#pragma once
// Everything a scheme needs to evaluate SPH sums: the particles, the kernel, the cell grid and the neighbour
// list, the periodic ghosts, the wall groups and the physical constants of the case. Schemes (solvers/) hold a
// reference to one ParticleSystem and read and update its fields.
#include <array>
#include <cstdint>
#include <vector>

#include "case/case.hpp"
#include "core/communicator.hpp"
#include "core/vec.hpp"
#include "geometry/scene.hpp"
#include "kernels/kernel.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/halo.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"

namespace isph {

template <int Dim>
class ParticleSystem {
 public:
  ParticleSystem(const Case& c, Scene<Dim> scene, Communicator comm = Communicator());

  /// Rebuild ghosts, the cell grid and the neighbour lists for the current positions; every
  /// `reorder_interval` steps first reorder the owned particles by cell for memory locality.
  void update_neighbours(std::int64_t step);

  /// Inside the domain along every non-periodic axis (a periodic axis wraps at the next neighbour update).
  bool inside_domain(const Vec<Dim>& x) const {
    for (int d = 0; d < Dim; ++d)
      if (!periodic[d] && !(x[d] >= domain.lo[d] && x[d] <= domain.hi[d])) return false;
    return true;
  }

  /// Volume V_j = m_j / rho_j.
  double volume(std::size_t j) const { return particles.mass[j] / particles.density[j]; }

  std::size_t n_owned() const { return particles.n_owned(); }

  /// Counts over all processes.
  std::int64_t global_count(Kind k) const { return comm.sum(static_cast<std::int64_t>(particles.count_kind(k))); }

  Particles<Dim> particles;
  std::vector<WallGroup<Dim>> groups;
  Box<Dim> domain;
  std::vector<Box<Dim>> tank_interiors;
  std::array<bool, Dim> periodic{};
  Kernel<Dim> kernel;
  CellGrid<Dim> grid;
  NeighbourList neighbours;
  Halo<Dim> halo;
  Communicator comm;

  double dx;            ///< initial particle spacing
  double rho0;          ///< reference density
  double nu;            ///< kinematic viscosity
  Vec<Dim> gravity;     ///< gravitational acceleration (balanced by hydrostatic pressure at walls)
  Vec<Dim> body_force;  ///< additional body force per unit mass (e.g. a channel-flow drive)
  double fluid_height;  ///< initial vertical extent of the fluid
  double fluid_top;     ///< initial height of the fluid surface
  int reorder_interval;
  std::int64_t reorder_count = 0;  ///< reorders so far: the PPE row order changes with each

 private:
  Box<Dim> grid_box() const;
};

}  // namespace isph
