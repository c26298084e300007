// Prescribed wall motions (src/motion/prescribed_motion.hpp): the piston stroke against Biesel's transfer function
// and the dispersion relation, velocity and acceleration against centred differences of the displacement (so that
// what enters the wall boundary treatment is the derivative of where the wall is put), the start at rest and the
// stop of the sinusoidal envelope, and Goring's paddle ODE.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "motion/prescribed_motion.hpp"

namespace {

using isph::MotionSpec;
using isph::RigidState;

constexpr double g = 9.81;

MotionSpec sinusoidal(double period, double phase, double ramp, double stop) {
  MotionSpec m;
  m.type = "sinusoidal";
  m.amplitude = {0.03, 0.01};
  m.angle_amplitude = 0.05;
  m.centre = {0.5, 0.2};
  m.period = period;
  m.phase = phase;
  m.ramp = ramp;
  m.stop = stop;
  return m;
}

/// Largest mismatch of velocity and acceleration against centred differences of displacement and angle, scanned
/// over [t0, t1]; differences with step h have error O(h^2) times the third/fourth derivative.
template <class Motion>
double derivative_mismatch(const Motion& motion, double t0, double t1, double h) {
  double worst = 0.0;
  for (double t = t0; t <= t1; t += 0.0137) {
    const RigidState<2> m = motion.at(t - h), c = motion.at(t), p = motion.at(t + h);
    const double v = (p.displacement[0] - m.displacement[0]) / (2 * h);
    const double a = (p.displacement[0] - 2 * c.displacement[0] + m.displacement[0]) / (h * h);
    const double w = (p.angle - m.angle) / (2 * h);
    worst = std::max(
        {worst, std::abs(v - c.velocity[0]), std::abs(a - c.acceleration[0]), std::abs(w - c.angular_velocity)});
  }
  return worst;
}

}  // namespace

TEST_CASE("wave number solves the linear dispersion relation", "[unit][motion]") {
  for (double period : {0.8, 1.2, 3.0})
    for (double depth : {0.2, 0.5, 2.0}) {
      const double k = isph::wave_number(period, depth, g);
      const double omega = 2.0 * M_PI / period;
      // Newton stops at a relative step of 1e-14.
      CHECK(g * k * std::tanh(k * depth) == Approx(omega * omega).epsilon(1e-12));
    }
}

TEST_CASE("piston stroke follows Biesel's transfer function", "[unit][motion]") {
  // cases/wavemaker.yaml: H = 0.05 m, T = 1.2 s, h = 0.5 m; k h = 1.5337, H/S = 2 (cosh 2kh - 1)/(sinh 2kh + 2kh).
  double k = 0.0;
  const double stroke = isph::piston_stroke(0.05, 1.2, 0.5, g, &k);
  const double kh = k * 0.5;
  CHECK(stroke == Approx(0.05 * (std::sinh(2 * kh) + 2 * kh) / (2 * (std::cosh(2 * kh) - 1))).epsilon(1e-14));
  // Independent value (docs/validation.md, the case header): k = 3.0675 1/m, S = 0.03529 m.
  CHECK(k == Approx(3.06747).epsilon(1e-5));
  CHECK(stroke == Approx(0.035292).epsilon(1e-4));
  // Shallow-water limit: H/S -> k h, so S -> H / (k h).
  double k_shallow = 0.0;
  const double s_shallow = isph::piston_stroke(0.01, 20.0, 0.1, g, &k_shallow);
  CHECK(s_shallow * k_shallow * 0.1 / 0.01 == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("sinusoidal motion: derivatives, start at rest, stop", "[unit][motion]") {
  const auto ramped = isph::make_motion<2>(sinusoidal(1.3, 0.0, 1.3, 4 * 1.3), "test");
  // Centred differences with h = 1e-4 s: error ~ h^2 A omega^4 / 12 ~ 1e-9; 1e-6 leaves room for round-off
  // (1e-16 / h^2 = 1e-8 in the acceleration difference).
  CHECK(derivative_mismatch(*ramped, 0.01, 8.0, 1e-4) < 1e-6);
  const RigidState<2> start = ramped->at(0.0);
  CHECK(start.displacement.norm() == 0.0);
  CHECK(start.velocity.norm() == 0.0);
  // After stop + one period the wall is back where it started, at rest.
  const RigidState<2> end = ramped->at(4 * 1.3 + 1.3 + 0.5);
  CHECK(end.displacement.norm() == 0.0);
  CHECK(end.velocity.norm() == 0.0);
  CHECK(end.angle == 0.0);
  // With a phase and no ramp the wall still starts where it was generated.
  const auto phased = isph::make_motion<2>(sinusoidal(1.0, 0.7, 0.0, -1.0), "test");
  CHECK(phased->at(0.0).displacement.norm() == 0.0);
  CHECK(phased->at(0.0).angle == 0.0);
  CHECK(derivative_mismatch(*phased, 0.01, 3.0, 1e-4) < 1e-6);
}

TEST_CASE("Goring paddle follows dX/dt = c eta / (d + eta)", "[unit][motion]") {
  MotionSpec m;
  m.type = "solitary";
  m.wave_height = 0.02;
  m.depth = 0.2;
  m.gravity = g;
  const auto paddle = isph::make_motion<2>(m, "test");
  const double c = std::sqrt(g * (0.2 + 0.02)), kk = std::sqrt(3 * 0.02 / (4 * 0.2 * 0.2 * 0.2));
  const double t0 = 4.0 / (kk * c);
  double worst = 0.0;
  for (double t = 0.05; t < 2 * t0; t += 0.05) {
    const RigidState<2> s = paddle->at(t);
    const double x = s.displacement[0];
    const double sech = 1.0 / std::cosh(kk * (c * (t - t0) - x));
    const double eta = 0.02 * sech * sech;
    worst = std::max(worst, std::abs(s.velocity[0] - c * eta / (0.2 + eta)));
  }
  // The velocity is the ODE's right-hand side at the tabulated position: exact up to the position's interpolation
  // error (~2e-8 m) times d(rate)/dX (~ c K, 2 1/s).
  CHECK(worst < 1e-6);
  // Total stroke of a solitary-wave paddle: S = sqrt(16 H d / 3) (Goring 1978), within 0.1% (the motion starts and
  // ends where eta is 0.1% of H, and the table ends at 2 t0 + 2/(K c)).
  CHECK(paddle->at(100.0).displacement[0] == Approx(std::sqrt(16 * 0.02 * 0.2 / 3)).epsilon(2e-3));
}

namespace {

/// The message of the InputError that parsing a 2D time series throws; "" if it parses.
std::string series_error(const std::string& text) {
  try {
    isph::parse_time_series(text, "s.csv", 2);
  } catch (const isph::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("time series: decimal cells only, a fixed number of columns, increasing times", "[unit][motion]") {
  using Catch::Matchers::Contains;
  const auto table = isph::parse_time_series("time,dx,dy\n0,0,0\n\n0.5, 1e-3 ,2\n1,0,0,0.1\n", "s.csv", 2);
  CHECK(table.time == std::vector<double>{0.0, 0.5, 1.0});
  CHECK(table.displacement == std::vector<double>{0, 0, 1e-3, 2, 0, 0});
  CHECK(table.angle == std::vector<double>{0.0, 0.0, 0.1});
  CHECK_THAT(series_error("t\n0,0,0\n0.01abc,0,0\n"), Contains("s.csv:3: '0.01abc' is not a number"));
  CHECK_THAT(series_error("t\n0,0,0\n0x1p-4,0,0\n"), Contains("s.csv:3: '0x1p-4' is not a number"));
  CHECK_THAT(series_error("t\n0,0,0\n1,nan,0\n"), Contains("'nan' is not a number"));
  CHECK_THAT(series_error("t\n0,0,0\n1,0\n"), Contains("s.csv:3: expected time,dx,dy[,theta]"));
  // A row of a million cells is refused at the fifth, not split into a million values first.
  std::string wide = "t\n0";
  for (int k = 0; k < 1000000; ++k) wide += ",0";
  CHECK_THAT(series_error(wide), Contains("s.csv:2: more than 4 values"));
  CHECK_THAT(series_error("t\n1,0,0\n1,0,0\n"), Contains("times must increase"));
  CHECK_THAT(series_error("t\n1,0,0\n"), Contains("at least two rows"));
  // A file named by several blocks is read once; /dev/zero is refused at the size limit.
  isph::TimeSeriesFiles files;
  CHECK_THROWS_WITH(files.get("/dev/zero", 2, "c.yaml:3: motion"),
                    Contains("c.yaml:3: motion: /dev/zero: the time series is larger than the limit of 16 MiB"));
}
