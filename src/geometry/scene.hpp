#pragma once
// Turning the case file's geometry blocks into particles.
//
//   fluid_box  fluid particles on a square/cubic lattice of spacing dx, at cell centres min + (k + 1/2) dx.
//   wall_box   a solid block of wall particles on the same kind of lattice.
//   tank       a box whose interior [min, max] is empty, surrounded by `layers` layers of wall particles (by
//              default enough for a fluid particle touching the wall to have a full kernel support), with an
//              optional open top. The first wall layer sits dx/2 outside the wall face and the first fluid layer
//              dx/2 inside it, so that each particle stands for a dx^Dim volume and there is no gap at the wall.
//
// Each wall block is a named wall group (for forces and prescribed motion). Checks made here: fluid overlapping
// a wall, fluid boxes overlapping each other, fluid outside every tank, probes outside the domain, and a
// particle count too large for the machine's memory (estimated before anything is allocated).
#include <string>
#include <vector>

#include <memory>
#include "case/case.hpp"

#include "core/vec.hpp"
#include "motion/prescribed_motion.hpp"
#include "particles/particles.hpp"

namespace isph {

template <int Dim>
struct WallGroup {
  std::string name;
  std::shared_ptr<const PrescribedMotion<Dim>> motion;  ///< null for a fixed wall

  /// Rigid state of the group at time t (zero for a fixed wall).
  RigidState<Dim> at(double t) const { return motion ? motion->at(t) : RigidState<Dim>(); }
};

template <int Dim>
struct Scene {
  Particles<Dim> particles;
  std::vector<WallGroup<Dim>> groups;
  Box<Dim> domain;  ///< particles leaving it stop the run
  std::vector<Box<Dim>> tank_interiors;
  double fluid_height = 0.0;  ///< vertical extent of the initial fluid (for reference scales)
  double fluid_top = 0.0;     ///< highest point of the initial fluid volume
};

/// Bytes per particle used to estimate memory before generating particles: a generous bound on what a particle
/// costs with the ISPH scheme (fields, neighbour list, matrix row, hypre hierarchy).
inline double estimated_bytes_per_particle(int dim) { return dim == 2 ? 2500.0 : 12000.0; }

/// Number of particles the geometry blocks will generate, computed without generating them.
double estimate_particle_count(const Case& c);

/// Generate all particles of the case. Throws InputError naming the block (file:line) for every geometry error.
template <int Dim>
Scene<Dim> build_scene(const Case& c);

}  // namespace isph
