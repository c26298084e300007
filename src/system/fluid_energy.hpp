#pragma once
// The fluid's mechanical energy, for log.csv: a run's energy budget without a special build. In an inviscid,
// non-dissipative flow without moving walls, kinetic + potential is conserved; what a scheme adds or removes shows
// in their sum (docs/theory.md uses it for the standing wave's decay rate; docs/output.md defines the columns).
#include "system/particle_system.hpp"

namespace isph {

struct FluidEnergy {
  double kinetic = 0.0;    ///< sum over fluid particles of m |u|^2 / 2 (J, in 2D J per metre of span)
  double potential = 0.0;  ///< sum over fluid particles of -m g . r, zero at the origin (same units)
};

/// The owned fluid particles' energies, summed over all processes (collective).
template <int Dim>
FluidEnergy fluid_energy(const ParticleSystem<Dim>& s);

}  // namespace isph
