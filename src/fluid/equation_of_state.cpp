#include "fluid/equation_of_state.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace isph {

EquationOfState::EquationOfState(const std::string& type, double rho0, double c0) : rho0_(rho0), c0_(c0) {
  if (type == "tait") {
    type_ = Type::tait;
  } else if (type == "linear") {
    type_ = Type::linear;
  } else {
    throw InputError("wcsph.equation_of_state: unknown equation of state '" + type + "' (tait or linear)");
  }
}

double EquationOfState::pressure(double rho) const {
  if (type_ == Type::linear) return c0_ * c0_ * (rho - rho0_);
  const double b = c0_ * c0_ * rho0_ / tait_gamma;
  return b * (std::pow(rho / rho0_, tait_gamma) - 1.0);
}

double EquationOfState::density(double p) const {
  if (type_ == Type::linear) return rho0_ + p / (c0_ * c0_);
  const double b = c0_ * c0_ * rho0_ / tait_gamma;
  // A tension p <= -B would give a non-positive base: the floor keeps rho positive (a splash in tension).
  return rho0_ * std::pow(std::max(1.0 + p / b, 1e-3), 1.0 / tait_gamma);
}

double EquationOfState::local_sound_speed(double rho) const {
  if (type_ == Type::linear) return c0_;
  // dp/drho = B gamma (rho/rho0)^(gamma-1) / rho0 = c0^2 (rho/rho0)^(gamma-1).
  return c0_ * std::pow(rho / rho0_, 0.5 * (tait_gamma - 1.0));
}

double weakly_compressible_sound_speed(double sound_speed, double expected_max_speed, double gravity,
                                       double fluid_height, double dx, double imposed_speed) {
  if (sound_speed > 0.0) return sound_speed;
  double u_max = expected_max_speed;
  if (!(u_max > 0.0)) u_max = std::sqrt(2.0 * gravity * std::max(fluid_height, dx));
  if (!(u_max > 0.0)) u_max = imposed_speed;
  // Still nothing: c0 = 0, for which the equation of state has no inverse (B = 0); a case error to report, not a
  // run to start.
  if (!(u_max > 0.0))
    throw InputError(
        "wcsph.sound_speed: no default c0 for a case without gravity, moving walls, body force or initial velocity; "
        "set wcsph.sound_speed, or wcsph.expected_max_speed to the largest flow speed expected");
  return 10.0 * u_max;
}

}  // namespace isph
