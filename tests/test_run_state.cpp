// The clock of a restarted run (io/run_state.hpp, reschedule): a frame stores the next frame and sample times of the
// run that wrote it; a restart with other output intervals (`--set time.output_interval=...`, which docs/usage.md
// allows) must follow the new ones from the restart time, and a restart with the same ones must keep the stored
// times bit for bit (a serial restart is bitwise identical to the uninterrupted run).
#include <catch2/catch.hpp>

#include "io/run_state.hpp"

namespace {

/// The clock as the run leaves it in the frame written at the k-th multiple of `interval`: time and next output
/// both sums of the interval, as solvers/simulation.cpp accumulates them, not products.
isph::RunState frame_clock(int k, double interval, double probe_interval) {
  isph::RunState s;
  for (int i = 0; i < k; ++i) s.time += interval;
  s.next_output = s.time + interval;
  s.next_probe = s.time + probe_interval;
  return s;
}

}  // namespace

TEST_CASE("reschedule: the same intervals keep the stored clock exactly", "[run_state]") {
  for (int k : {1, 7, 10, 333}) {
    const isph::RunState stored = frame_clock(k, 0.1, 0.01);
    isph::RunState s = stored;
    isph::reschedule(s, 0.1, 0.01);
    CHECK(s.next_output == stored.next_output);  // exact: bitwise restarts depend on it
    CHECK(s.next_probe == stored.next_probe);
  }
  // A checkpoint between frames: its next frame is still the next multiple, kept.
  isph::RunState checkpoint = frame_clock(5, 0.1, 0.01);
  checkpoint.time += 0.037;
  const double next = checkpoint.next_output;
  isph::reschedule(checkpoint, 0.1, 0.01);
  CHECK(checkpoint.next_output == next);
}

TEST_CASE("reschedule: a changed output interval applies from the restart time", "[run_state]") {
  // Cut from 0.1 to 1e-4 s at t = 1 s (the case that found it): the next frame 1e-4 s on, not at 1.1 s.
  isph::RunState s = frame_clock(10, 0.1, 0.01);
  isph::reschedule(s, 1e-4, 0.01);
  CHECK(s.next_output == Approx(1.0001).epsilon(1e-12));
  // Lengthened to 0.25 s: the first multiple of 0.25 after 1 s, although 1.1 s lies within one new interval.
  s = frame_clock(10, 0.1, 0.01);
  isph::reschedule(s, 0.25, 0.01);
  CHECK(s.next_output == Approx(1.25).epsilon(1e-12));
  // A probe interval cut from 0.01 s to every step: the next sample at once.
  s = frame_clock(10, 0.1, 0.01);
  isph::reschedule(s, 0.1, 0.0);
  CHECK(s.next_probe == s.time);
  // Lengthened: the stored sample time comes first, then the new interval applies from it.
  s = frame_clock(10, 0.1, 0.01);
  const double probe = s.next_probe;
  isph::reschedule(s, 0.1, 0.5);
  CHECK(s.next_probe == probe);
}
