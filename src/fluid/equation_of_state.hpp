#pragma once
// The equation of state of the weakly compressible schemes, book eq. (1-1):
//
//   Tait (Batchelor 1967; Monaghan 1994):  p = B [(rho/rho0)^gamma - 1],  B = c0^2 rho0 / gamma,  gamma = 7
//   linear:                                p = c0^2 (rho - rho0)
//
// with its inverse rho(p), used for wall densities (Adami et al. 2012) and for the hydrostatic initial state.
// c0 is a numerical sound speed: 10 times the largest expected flow speed keeps density within about 1% of rho0
// (Monaghan 1994), which is what weakly compressible means.
#include <string>

namespace isph {

class EquationOfState {
 public:
  enum class Type { tait, linear };

  /// `type` is "tait" or "linear" (the case key wcsph.equation_of_state).
  EquationOfState(const std::string& type, double rho0, double c0);

  double pressure(double rho) const;
  double density(double p) const;

  /// The reference sound speed c0.
  double sound_speed() const { return c0_; }
  /// The sound speed c(rho) = sqrt(dp/drho) at density rho: c0 for the linear law, c0 (rho/rho0)^((gamma-1)/2)
  /// for Tait.
  double local_sound_speed(double rho) const;
  double reference_density() const { return rho0_; }
  Type type() const { return type_; }
  /// "Tait" or "linear", for the log.
  const char* name() const { return type_ == Type::tait ? "Tait" : "linear"; }

  static constexpr double tait_gamma = 7.0;

 private:
  Type type_;
  double rho0_, c0_;
};

/// The sound speed c0 of a weakly compressible run: `sound_speed` if positive, else 10 U with U =
/// `expected_max_speed` if positive, else U = sqrt(2 |g| H) (the speed of a column of height H falling, book
/// section 1.3.1), H the initial fluid height, at least dx; without gravity U = `imposed_speed`, the largest speed the
/// case sets (initial fluid and wall velocities, the Poiseuille speed of a body force). Throws InputError when that
/// leaves U = 0.
double weakly_compressible_sound_speed(double sound_speed, double expected_max_speed, double gravity,
                                       double fluid_height, double dx, double imposed_speed = 0.0);

}  // namespace isph
