// The weakly compressible equation of state, book eq. (1-1) (src/fluid/equation_of_state.hpp): pressure and
// density are inverse to each other, p(rho0) = 0, and dp/drho at rho0 is c0^2 (the sound speed it is named after).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "fluid/equation_of_state.hpp"

TEST_CASE("equation of state: density(pressure(rho)) = rho, p(rho0) = 0, dp/drho = c0^2", "[eos]") {
  const double rho0 = 1000.0, c0 = 25.0;
  for (const char* type : {"tait", "linear"}) {
    const isph::EquationOfState eos(type, rho0, c0);
    INFO("equation of state " << type);
    CHECK(eos.pressure(rho0) == 0.0);
    // Round trip over +-5% of rho0, further than a weakly compressible run goes (about 1%): relative round-off
    // of a pow and its inverse, a few 1e-16, so 1e-13.
    for (double r = 0.95 * rho0; r <= 1.05 * rho0; r += 0.001 * rho0)
      CHECK(std::abs(eos.density(eos.pressure(r)) - r) < 1e-13 * rho0);
    // Central difference with step 1e-4 rho0: its truncation error p''' h^2 / 6 is about 1e-8 c0^2 for Tait.
    const double h = 1e-4 * rho0;
    const double slope = (eos.pressure(rho0 + h) - eos.pressure(rho0 - h)) / (2 * h);
    CHECK(std::abs(slope - c0 * c0) < 1e-6 * c0 * c0);
    // The local sound speed (the Riemann solver's c_i) is sqrt(dp/drho) away from rho0 too; same difference step.
    for (const double r : {0.97 * rho0, 1.03 * rho0}) {
      const double local = (eos.pressure(r + h) - eos.pressure(r - h)) / (2 * h);
      CHECK(std::abs(eos.local_sound_speed(r) * eos.local_sound_speed(r) - local) < 1e-6 * c0 * c0);
    }
  }
  CHECK(isph::weakly_compressible_sound_speed(0.0, 2.0, 9.81, 1.0, 0.01) == 20.0);
  CHECK(isph::weakly_compressible_sound_speed(30.0, 2.0, 9.81, 1.0, 0.01) == 30.0);
  CHECK(std::abs(isph::weakly_compressible_sound_speed(0.0, 0.0, 9.81, 0.5, 0.01) - 10 * std::sqrt(9.81)) < 1e-12);
  // No gravity: the speed the case imposes; and with none, no default c0 (it would be 0, the equation of state
  // singular).
  CHECK(isph::weakly_compressible_sound_speed(0.0, 0.0, 0.0, 0.5, 0.01, 2.5e-5) == 10 * 2.5e-5);
  CHECK_THROWS_AS(isph::weakly_compressible_sound_speed(0.0, 0.0, 0.0, 0.5, 0.01), isph::InputError);
}
