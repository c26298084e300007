#pragma once
// The scalar state of a run between two steps, beyond the particle fields: what a frame must carry so that a run
// restarted from it continues exactly as the uninterrupted run would have (docs/usage.md, "restart").
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace isph {

struct RunState {
  double time = 0.0;
  std::int64_t step = 0;
  std::int64_t next_frame = 0;  ///< index of the next regular frame to write
  double next_output = 0.0;     ///< time of the next regular frame
  double next_probe = 0.0;      ///< time of the next probe/gauge sample
  bool checkpoint = false;      ///< written on an interrupt rather than at an output time
};

/// The clock of a restarted run under its own output intervals. A frame stores the next frame and sample times of
/// the run that wrote it; `--set time.output_interval=...` on restart (docs/usage.md allows it) would otherwise
/// take effect only after the old schedule's next frame, up to one old interval later (found 2026-12-22: a restart at
/// t = 1 s with the interval cut from 0.1 to 1e-4 s to look at an event wrote one frame, at the end, by t = 1.01 s).
/// A stored frame time that is the next multiple of `output_interval` after t is kept as it is: it is a sum of
/// intervals, not a product, and an unchanged case must restart bitwise. Otherwise the next frame is the first
/// multiple of the new interval after t (frames are written at multiples of it, docs/case-files.md). The next sample
/// comes at most one new `probe_interval` after t.
inline void reschedule(RunState& state, double output_interval, double probe_interval) {
  const double t = state.time;
  const double tiny = 1e-9 * output_interval;
  const double multiples = state.next_output / output_interval;
  const bool on_schedule = state.next_output > t + tiny && state.next_output <= t + output_interval + tiny &&
                           std::abs(multiples - std::round(multiples)) < 1e-6;
  if (!on_schedule) state.next_output = (std::floor((t + tiny) / output_interval) + 1.0) * output_interval;
  state.next_probe = std::min(state.next_probe, t + probe_interval);
}

}  // namespace isph
