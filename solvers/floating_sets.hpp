#pragma once
// Floating sets of the PPE: connected sets of rows (rows coupled by a matrix entry) that no Dirichlet value
// reaches, such as fluid enclosed by walls or a droplet in flight, whose pressure is determined only up to a
// constant. Each such set gets the mean source of its fluid rows removed (its equations are compatible only if
// the sources balance) and its first row pinned to its present pressure (ppe_assembly.hpp).
//
// A set can span several MPI ranks: a rank holding only the deep part of a tank sees no free-surface row of its
// own, yet its rows are anchored through the rows of another rank. The sets are therefore found over all ranks:
// a union-find over each rank's own couplings, then min-label propagation across rank boundaries through the
// ghosts (an anchored set carries the label -1, a floating one the smallest global row it holds), one round per
// rank-to-rank hop, until no label changes anywhere; the sums over a floating set and the choice of its first row
// (the smallest global row) are global. On one rank this is the serial union-find.
#include <vector>

#include "solvers/ppe_assembly.hpp"
#include "system/particle_system.hpp"

namespace isph {

/// `anchored[r]` (per local row): the row is a Dirichlet row or holds a Dirichlet neighbour. Removes the mean
/// fluid source of every floating set from its fluid rows and pins the set's first row (only its diagonal is
/// kept, its right-hand side is the diagonal times the particle's present pressure); sets sys.n_pinned to the
/// pinned rows of this rank. Collective.
template <int Dim>
void pin_floating_sets(const ParticleSystem<Dim>& s, const std::vector<char>& anchored, PpeSystem& sys);

}  // namespace isph
