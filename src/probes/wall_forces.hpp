#pragma once
// The force the fluid exerts on each wall group, written to forces.csv as `time,<group>_fx,<group>_fy[,_fz]`
// (per unit depth in 2D).
//
// Method: the pressure force between a fluid particle i and a wall particle j in the symmetric, momentum-conserving
// SPH form, f_ij = -V_i V_j (p_i + p_j) grad_i W_ij on the fluid, so the wall receives
//
//     F_group = sum_{fluid i} sum_{wall j in group} V_i V_j (p_i + p_j) grad_i W_ij
//
// with the wall pressures p_j extrapolated from the fluid (Adami et al. 2012, wall_boundary.hpp). For fluid at rest
// this is the integral of the hydrostatic pressure over the wetted wall. Summed over processes.
#include <string>
#include <vector>

#include "boundary/wall_boundary.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// CSV column names for the groups of a system: <group>_fx, <group>_fy[, <group>_fz].
template <int Dim>
std::vector<std::string> wall_force_columns(const ParticleSystem<Dim>& s);

/// Forces on every group, flattened in the order of wall_force_columns. Updates the wall pressures for time t.
template <int Dim>
std::vector<double> wall_forces(ParticleSystem<Dim>& s, double t);

}  // namespace isph
