#pragma once
// Prescribed rigid motion of a wall group (book section 4.4): a translation d(t) and, in 2D, a rotation theta(t)
// about a fixed centre c, so that a wall particle with reference position r0 is at
//
//     r(t) = c + d(t) + R(theta(t)) (r0 - c)
//
// with velocity d'(t) + theta'(t) e_z x (r - c - d) and acceleration d'' + theta'' e_z x q - theta'^2 q,
// q = r - c - d. Motions (case key `motion` of a wall block, docs/case-files.md):
//
//   constant     d = v t                                          (the block's `velocity`)
//   sinusoidal   d = A e(t) (sin(2 pi t / T + phase) - sin(phase)), theta = Theta e(t) (sin(2 pi t / T + phase)
//                - sin(phase)), with the ramp/stop envelope e(t) below
//   piston       regular waves of height H and period T on depth h from a piston wavemaker: stroke S from the
//                linear transfer function H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) (Biesel), omega^2 = g k tanh kh,
//                d = (S/2) sin(omega t) along x, ramped up over `ramp` seconds
//   solitary     Goring's (1978) paddle motion for a solitary wave of height H on depth d:
//                dX/dt = c eta(X, t) / (d + eta(X, t)),  eta = H sech^2(K (c (t - t0) - X)),  c = sqrt(g (d + H)),
//                K = sqrt(3 H / (4 d^3)), t0 = 4 / (K c) so that the paddle starts at rest within 0.1% of H
//   time_series  d (and theta) read from a CSV file with columns time,dx,dy[,theta] and interpolated linearly;
//                velocity and acceleration by centred differences of the interpolant
//
// The ramp multiplies the displacement by r(t) = (1 - cos(pi t / ramp)) / 2 for t < ramp (and 1 after), which
// starts the motion with zero velocity.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace isph {

/// Position, velocity and acceleration of a rigid motion at one time.
template <int Dim>
struct RigidState {
  Vec<Dim> displacement = Vec<Dim>::Zero();
  Vec<Dim> velocity = Vec<Dim>::Zero();
  Vec<Dim> acceleration = Vec<Dim>::Zero();
  double angle = 0.0, angular_velocity = 0.0, angular_acceleration = 0.0;  ///< 2D rotation about `centre`
  Vec<Dim> centre = Vec<Dim>::Zero();

  /// Position, velocity and acceleration of a point with reference position r0.
  void point(const Vec<Dim>& r0, Vec<Dim>& r, Vec<Dim>& v, Vec<Dim>& a) const;
  /// A direction fixed in the body (d0 at t = 0), as it is now: rotated, never translated.
  Vec<Dim> direction(const Vec<Dim>& d0) const;
};

/// Parameters of a motion as read from the case file.
struct MotionSpec {
  std::string type = "none";      ///< none, constant, sinusoidal, piston, solitary, time_series
  std::vector<double> velocity;   ///< constant
  std::vector<double> amplitude;  ///< sinusoidal: displacement amplitude vector
  double angle_amplitude = 0.0;   ///< sinusoidal: rotation amplitude (rad), 2D
  std::vector<double> centre;     ///< rotation centre
  double period = 1.0;            ///< sinusoidal, piston
  double phase = 0.0;             ///< sinusoidal
  double ramp = 0.0;              ///< sinusoidal, piston: ramp-up time (s)
  double stop = -1.0;             ///< sinusoidal, piston: the motion stops (smoothly over one period) after this
  double wave_height = 0.0;       ///< piston, solitary
  double depth = 0.0;             ///< piston, solitary
  double gravity = 9.81;          ///< |g|, for the dispersion relation and the solitary wave speed
  std::string file;               ///< time_series CSV
  int line = 0;
};

template <int Dim>
class PrescribedMotion {
 public:
  virtual ~PrescribedMotion() = default;
  virtual RigidState<Dim> at(double t) const = 0;
  virtual std::string describe() const = 0;
};

/// Size limit of one time-series file, and of all the time-series files of one case together (docs/usage.md,
/// "Limits"). 16 MiB is 400 000 rows of "t,dx,dy,theta" at 40 bytes: a paddle signal sampled at 1 kHz for 400 s,
/// parsed in well under a second into 13 MB. The total bounds a case whose many blocks name many files; a file named
/// by several blocks is read once (TimeSeriesFiles).
constexpr std::size_t time_series_file_limit = std::size_t{16} << 20;
constexpr std::size_t time_series_total_limit = std::size_t{64} << 20;

/// The rows of one time-series file: time, Dim displacements, angle (0 when the file has no theta column).
struct TimeSeriesTable {
  int dimension = 2;
  std::vector<double> time;
  std::vector<double> displacement;  ///< Dim values per row
  std::vector<double> angle;
};

/// The time-series files of one case, each read (and checked) once, within time_series_total_limit together.
class TimeSeriesFiles {
 public:
  /// The table of `path` for a case of `dimension`; `at` ("file:line: motion") prefixes messages.
  std::shared_ptr<const TimeSeriesTable> get(const std::string& path, int dimension, const std::string& at);

 private:
  std::map<std::string, std::shared_ptr<const TimeSeriesTable>> tables_;
  std::size_t bytes_ = 0;
};

/// Read a time-series CSV file: a header line, then rows "time,dx,dy[,dz][,theta]" of decimal numbers with
/// increasing times. Throws InputError naming file:row and the cell.
TimeSeriesTable parse_time_series(const std::string& text, const std::string& path, int dimension);

/// Build a motion from its parameters. Throws InputError (naming `source`:line) for bad parameters or an unreadable
/// time-series file. Time-series files come from `files` (read once per case) or, without it, are read here.
template <int Dim>
std::unique_ptr<PrescribedMotion<Dim>> make_motion(const MotionSpec& spec, const std::string& source,
                                                   TimeSeriesFiles* files = nullptr);

/// Piston stroke S for waves of height H, period T on depth h (Biesel's linear transfer function), and k.
double piston_stroke(double height, double period, double depth, double gravity, double* wavenumber = nullptr);

/// Wavenumber of linear waves of period T on depth h: omega^2 = g k tanh(k h), by Newton's method.
double wave_number(double period, double depth, double gravity);

}  // namespace isph
