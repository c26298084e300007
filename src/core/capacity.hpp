#pragma once
// Resizing the per-step arrays without letting their capacity run away.
//
// std::vector::resize to a length n beyond the capacity allocates max(2 size, n) in libstdc++ (size +
// max(size, n - size)): the geometric growth that makes push_back cheap. The PPE's CSR arrays, the neighbour list
// and the particle fields with ghosts are resized every step to a length that creeps up by a fraction of a percent
// as the flow changes, so each growth doubled them and they ended up holding about twice what they used. Measured
// with heaptrack on the 2D dam break at 257 916 particles: the CSR values and columns took 120 MB for 60 MB of
// entries and the neighbour list 40 MB for 21 MB, a quarter of the peak heap (docs/benchmarks.md, memory).
#include <cstddef>

namespace isph {

/// Resize `v` to `n` entries (new entries value-initialised, existing ones kept); when that needs more room,
/// reserve n + n/16 (a fixed 6% headroom for the next steps' growth) instead of doubling.
template <class Vector, class... Value>
void resize_with_headroom(Vector& v, std::size_t n, const Value&... value) {
  if (n > v.capacity()) v.reserve(n + n / 16);
  v.resize(n, value...);
}

}  // namespace isph
