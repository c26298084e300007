// The step taken towards the next output (solvers/time_step.hpp, step_towards): it lands exactly on the stop and,
// once the stop is nearer than ten steps, splits the remainder into equal steps, at a steady dt none shorter than
// 90% of the scheme's dt (the ISPH pressure's error-removing part scales as 1/dt and 1/dt^2, so a short step shows
// up as a spike in the probes).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "solvers/time_step.hpp"

namespace {

/// Steps from t = 0 to `stop` with the scheme's dt = dt0 times a random factor in [1 - wobble, 1 + wobble]; returns
/// the shortest step over its dt and checks the landing. An output interval shorter than ten steps is split from
/// the start (k + 1 equal steps for a remainder between k and k + 1 steps): the bounds below are for intervals of
/// at least ten steps.
double shortest_step(double stop, double dt0, double wobble, std::mt19937& rng) {
  isph::Case::Time limits;
  std::uniform_real_distribution<double> factor(1.0 - wobble, 1.0 + wobble);
  double t = 0.0, shortest = 1.0;
  std::int64_t n = 0;
  while (t < stop) {
    const double dt = dt0 * factor(rng);
    const double taken = isph::step_towards(dt, t, stop, limits, n);
    REQUIRE(taken > 0.0);
    REQUIRE(taken <= dt);
    if (stop > 10.0 * dt0 * (1.0 + wobble)) shortest = std::min(shortest, taken / dt);
    t += taken;
    REQUIRE(++n < 1000000);
  }
  // Exact landing: the last step is the remainder itself, so t equals the stop up to the sum's round-off.
  CHECK(std::abs(t - stop) <= 1e-12 * stop);
  return shortest;
}

}  // namespace

TEST_CASE("step_towards: lands on the stop, no step under 0.9 dt at a steady dt", "[time_step]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> interval(0.001, 0.1), step(1e-5, 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    const double stop = interval(rng), dt0 = step(rng);
    // A steady dt: the remainder is first split when it lies between 9 and 10 steps, into 10 equal steps of more
    // than 0.9 dt, and every later remainder splits into the same steps (round-off aside: 1e-9).
    CHECK(shortest_step(stop, dt0, 0.0, rng) > 0.9 - 1e-9);
    // A dt that changes by up to 0.1% a step (the dam break's changes by about that): a dt falling just after a
    // split can add one more step, so the bound is the old rule's one half; it is the exception, not the rule.
    CHECK(shortest_step(stop, dt0, 0.001, rng) >= 0.5 - 1e-9);
  }
}

TEST_CASE("step_towards: a step below time.dt_min is an error naming the step", "[time_step]") {
  isph::Case::Time limits;
  limits.dt_min = 1e-6;
  CHECK_THROWS_AS(isph::step_towards(1e-7, 0.0, 1.0, limits, 42), isph::RunError);
  CHECK_THROWS_WITH(isph::step_towards(1e-7, 0.0, 1.0, limits, 42), Catch::Contains("step 42"));
}
