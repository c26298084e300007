#include "decomposition/space_filling_curve.hpp"

namespace isph {

// Skilling (2004) writes the Hilbert index H of a point in "transposed" form: Dim words X[0..Dim-1] of `bits` bits,
// H's bits being X[0] bit b-1, X[1] bit b-1, ..., X[Dim-1] bit b-1, X[0] bit b-2, ... The transform from axes to
// transposed index is a sequence of reflections and exchanges of the lower bits, level by level from the top
// (which orients the sub-cube the point lies in), followed by a Gray decoding of the bit sequence.

template <int Dim>
std::uint64_t hilbert_index(std::array<std::uint32_t, Dim> x, int bits) {
  const std::uint32_t top = bits > 0 ? 1u << (bits - 1) : 0u;
  // Orient: at each level q, reflect the lower bits of axis 0 where axis i has its level bit set, else swap the
  // lower bits of axes 0 and i.
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t lower = q - 1;
    for (int i = 0; i < Dim; ++i) {
      if (x[i] & q) {
        x[0] ^= lower;
      } else {
        const std::uint32_t swap = (x[0] ^ x[i]) & lower;
        x[0] ^= swap;
        x[i] ^= swap;
      }
    }
  }
  // Gray decode along the interleaved bit sequence.
  for (int i = 1; i < Dim; ++i) x[i] ^= x[i - 1];
  std::uint32_t flip = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (x[Dim - 1] & q) flip ^= q - 1;
  for (int i = 0; i < Dim; ++i) x[i] ^= flip;
  // Interleave: the most significant bits of all axes first.
  std::uint64_t h = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < Dim; ++i) h = (h << 1) | ((x[i] >> b) & 1u);
  return h;
}

template <int Dim>
std::array<std::uint32_t, Dim> hilbert_cell(std::uint64_t h, int bits) {
  std::array<std::uint32_t, Dim> x{};
  // De-interleave into the transposed form.
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < Dim; ++i) {
      const int shift = b * Dim + (Dim - 1 - i);
      x[i] |= static_cast<std::uint32_t>((h >> shift) & 1u) << b;
    }
  // Gray encode (the inverse of the decoding above).
  const std::uint32_t top_bit = bits > 0 ? 2u << (bits - 1) : 0u;
  std::uint32_t t = x[Dim - 1] >> 1;
  for (int i = Dim - 1; i > 0; --i) x[i] ^= x[i - 1];
  x[0] ^= t;
  // Undo the orientation, level by level from the bottom.
  for (std::uint32_t q = 2; q != top_bit; q <<= 1) {
    const std::uint32_t lower = q - 1;
    for (int i = Dim - 1; i >= 0; --i) {
      if (x[i] & q) {
        x[0] ^= lower;
      } else {
        const std::uint32_t swap = (x[0] ^ x[i]) & lower;
        x[0] ^= swap;
        x[i] ^= swap;
      }
    }
  }
  return x;
}

template std::uint64_t hilbert_index<2>(std::array<std::uint32_t, 2>, int);
template std::uint64_t hilbert_index<3>(std::array<std::uint32_t, 3>, int);
template std::array<std::uint32_t, 2> hilbert_cell<2>(std::uint64_t, int);
template std::array<std::uint32_t, 3> hilbert_cell<3>(std::uint64_t, int);

}  // namespace isph
