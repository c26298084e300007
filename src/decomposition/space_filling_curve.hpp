#pragma once
// The Hilbert space-filling curve on a 2^bits x ... x 2^bits grid of cells, in 2D and 3D.
//
// The curve visits every cell once, and consecutive cells along it share a face. Cutting the curve into P
// contiguous ranges therefore cuts space into P compact pieces with short boundaries, which is why it is the
// partitioner of particle codes (Warren & Salmon 1993; Guo et al. 2018, Comput. Phys. Commun. 233, who partition
// ISPH particles with Zoltan's Hilbert curve). The index is computed with Skilling's algorithm (J. Skilling 2004,
// "Programming the Hilbert curve", AIP Conf. Proc. 707:381): the cell coordinates are transformed in place into the
// "transposed" Hilbert index, whose bits, read across the axes from the most significant level down, are the index.
// O(bits x Dim) per cell, no tables.
#include <array>
#include <cstdint>

namespace isph {

/// Hilbert index of the cell with integer coordinates `cell` (each in [0, 2^bits)), in [0, 2^(Dim bits)).
/// Requires Dim * bits <= 63.
template <int Dim>
std::uint64_t hilbert_index(std::array<std::uint32_t, Dim> cell, int bits);

/// Inverse of hilbert_index: the cell coordinates of index `h`.
template <int Dim>
std::array<std::uint32_t, Dim> hilbert_cell(std::uint64_t h, int bits);

}  // namespace isph
