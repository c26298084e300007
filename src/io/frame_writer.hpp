#pragma once
// Frames: one HDF5 file per output time, the schema of docs/output.md (a contract other tools read):
//
//   /position (N x dim, float64)  /velocity (N x dim, float64)  /pressure (N)  /density (N)
//   /kind (N, int32: 0 fluid, 1 fixed wall, 2 moving wall)  /free_surface (N, uint8)  /id (N, int64)
//   root attributes: time (float64), step (int64), dimension (int32)
//
// and, as documented extensions that make a frame a restart point: /group (N, int32: wall group, -1 fluid),
// /mass (N, float64), /reference_position (N x dim: a wall particle's position at t = 0), and root attributes
// next_frame (int64), next_output and next_probe (float64), checkpoint (int32: 1 for a checkpoint written on an
// interrupt).
//
// Rows are the owned particles of all processes, rank by rank (`id` gives a stable order). The file is written
// collectively with parallel HDF5 under a temporary name, flushed to disk (fsync) and renamed, so a frame is
// never seen half-written under its final name, whatever happens to the process.
#include <cstdint>
#include <string>

#include "core/communicator.hpp"
#include "io/run_state.hpp"
#include "particles/particles.hpp"

namespace isph {

struct FrameInfo {
  double time = 0.0;
  std::int64_t step = 0;
  std::int64_t n_particles = 0;  ///< global row count
  std::string file;              ///< file name relative to the frames directory
};

/// Write a frame to `dir/name`; returns its description. Throws IoError naming the path on any failure.
template <int Dim>
FrameInfo write_frame(const std::string& dir, const std::string& name, const Particles<Dim>& particles,
                      const RunState& state, const Communicator& comm);

/// Frame file name for an index: frame_000042.h5.
std::string frame_file_name(const std::string& prefix, std::int64_t index);

}  // namespace isph
