#pragma once
// Ghost particles for periodic boundaries (book section 4.6).
//
// A ghost is a copy of an owned particle shifted by whole periods, created for every particle within one
// kernel support of a periodic face, so that neighbour sums, the PPE and every operator see the periodic
// continuation without any special case in their loops. Ghosts are appended after the owned particles
// (Particles: owned first, ghosts after). After a scheme updates a field on the owned particles it calls
// update() to copy the new values to the ghosts.
//
// The same structure carries MPI halo copies once particles are distributed: a ghost then has a remote source.
#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "core/vec.hpp"
#include "particles/particles.hpp"

namespace isph {

template <int Dim>
class Halo {
 public:
  /// Wrap owned particles back into the domain along periodic axes, then (re)build the ghosts of all particles
  /// within `radius` of a periodic face. `periodic[d]` enables axis d; `domain` gives the period.
  void build(Particles<Dim>& p, const Box<Dim>& domain, const std::array<bool, Dim>& periodic, double radius);

  /// Copy the owned values of a per-particle array to its ghost entries (resizing it to p.size() first).
  template <class T>
  void update(std::vector<T>& field, std::size_t n_owned) const {
    ISPH_VERIFY(field.size() >= n_owned,
                "a field of " << field.size() << " entries for " << n_owned << " owned particles");
    field.resize(n_owned + source_.size());
    for (std::size_t k = 0; k < source_.size(); ++k) field[n_owned + k] = field[source_[k]];
  }

  /// Owned particle each ghost copies.
  const std::vector<std::int32_t>& source() const { return source_; }
  std::size_t n_ghost() const { return source_.size(); }

 private:
  std::vector<std::int32_t> source_;
};

}  // namespace isph
