#pragma once
// Restarting a run (docs/usage.md, "restart"): finding the frame to continue from, and trimming what the earlier
// run wrote after that point, so that the continued run produces exactly the outputs the uninterrupted run would
// have.
//
//   find_restart_frame(DIR)       the newest complete frame or checkpoint (by step) in DIR/frames that reads back
//   find_restart_frame(FILE.h5)   that frame
//   trim_outputs_after(DIR, s)    drop frames and checkpoints after state s, and CSV rows at or after its time
#include <string>
#include <vector>

#include "io/frame_reader.hpp"
#include "io/frame_writer.hpp"
#include "io/run_state.hpp"

namespace isph {

template <int Dim>
struct RestartPoint {
  std::string path;  ///< the frame file
  FrameData<Dim> frame;
};

/// The frame a restart continues from (see above). Throws IoError when there is none, or when the frame lacks the
/// restart data.
template <int Dim>
RestartPoint<Dim> find_restart_frame(const std::string& restart);

/// Remove the frames, checkpoints and failure frames of `dir`/frames written after `state`, and the rows of
/// probes.csv, gauges.csv, forces.csv (time >= state.time: the continued run samples that time again) and log.csv
/// (step > state.step). Returns the regular frames kept, in order, for the XDMF index. Root process only.
template <int Dim>
std::vector<FrameInfo> trim_outputs_after(const std::string& dir, const RunState& state);

}  // namespace isph
