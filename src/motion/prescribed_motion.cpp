#include "motion/prescribed_motion.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "core/text.hpp"

namespace isph {

template <int Dim>
void RigidState<Dim>::point(const Vec<Dim>& r0, Vec<Dim>& r, Vec<Dim>& v, Vec<Dim>& a) const {
  Vec<Dim> q = r0 - centre;
  if (Dim == 2 && angle != 0.0) {
    const double c = std::cos(angle), s = std::sin(angle);
    const double qx = q[0], qy = q[1];
    q[0] = c * qx - s * qy;
    q[1] = s * qx + c * qy;
  }
  r = centre + displacement + q;
  v = velocity;
  a = acceleration;
  if (Dim == 2 && (angular_velocity != 0.0 || angular_acceleration != 0.0)) {
    Vec<Dim> perp = Vec<Dim>::Zero();  // e_z x q
    perp[0] = -q[1];
    perp[1] = q[0];
    v += angular_velocity * perp;
    a += angular_acceleration * perp - angular_velocity * angular_velocity * q;
  }
}

template <int Dim>
Vec<Dim> RigidState<Dim>::direction(const Vec<Dim>& d0) const {
  Vec<Dim> d = d0;
  if (Dim == 2 && angle != 0.0) {
    const double c = std::cos(angle), s = std::sin(angle);
    d[0] = c * d0[0] - s * d0[1];
    d[1] = s * d0[0] + c * d0[1];
  }
  return d;
}

double wave_number(double period, double depth, double gravity) {
  const double omega = 2.0 * M_PI / period;
  // Newton on f(k) = g k tanh(k h) - omega^2, from the deep-water value (f is increasing and convex in k).
  double k = std::max(omega * omega / gravity, omega / std::sqrt(gravity * depth));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * depth);
    const double f = gravity * k * t - omega * omega;
    const double df = gravity * (t + k * depth * (1.0 - t * t));
    const double step = f / df;
    k -= step;
    if (std::abs(step) < 1e-14 * k) break;
  }
  return k;
}

double piston_stroke(double height, double period, double depth, double gravity, double* wavenumber) {
  const double k = wave_number(period, depth, gravity);
  if (wavenumber) *wavenumber = k;
  const double kh2 = 2.0 * k * depth;
  const double ratio = 2.0 * (std::cosh(kh2) - 1.0) / (std::sinh(kh2) + kh2);  // H/S, Biesel
  return height / ratio;
}

namespace {

/// Smooth start and optional stop: e(t), e'(t), e''(t).
struct Envelope {
  double ramp = 0.0, stop = -1.0, fade = 1.0;
  void at(double t, double& e, double& de, double& dde) const {
    e = 1.0, de = 0.0, dde = 0.0;
    if (ramp > 0.0 && t < ramp) {
      const double w = M_PI / ramp;
      e = 0.5 * (1.0 - std::cos(w * t));
      de = 0.5 * w * std::sin(w * t);
      dde = 0.5 * w * w * std::cos(w * t);
    }
    if (stop >= 0.0 && t > stop) {
      double f = 0.0, df = 0.0, ddf = 0.0;
      if (t < stop + fade) {
        const double w = M_PI / fade;
        f = 0.5 * (1.0 + std::cos(w * (t - stop)));
        df = -0.5 * w * std::sin(w * (t - stop));
        ddf = -0.5 * w * w * std::cos(w * (t - stop));
      }
      // product rule with the (by then complete) ramp
      dde = dde * f + 2.0 * de * df + e * ddf;
      de = de * f + e * df;
      e *= f;
    }
  }
};

template <int Dim>
Vec<Dim> to_vec(const std::vector<double>& v) {
  Vec<Dim> x = Vec<Dim>::Zero();
  for (int d = 0; d < Dim && d < static_cast<int>(v.size()); ++d) x[d] = v[d];
  return x;
}

template <int Dim>
class ConstantMotion : public PrescribedMotion<Dim> {
 public:
  explicit ConstantMotion(const Vec<Dim>& v) : v_(v) {}
  RigidState<Dim> at(double t) const override {
    RigidState<Dim> s;
    s.displacement = t * v_;
    s.velocity = v_;
    return s;
  }
  std::string describe() const override { return "constant velocity"; }

 private:
  Vec<Dim> v_;
};

/// d = A e(t) (sin(omega t + phase) - sin(phase)), theta likewise with Theta; also the piston wavemaker.
template <int Dim>
class SinusoidalMotion : public PrescribedMotion<Dim> {
 public:
  SinusoidalMotion(const Vec<Dim>& amplitude, double angle, const Vec<Dim>& centre, double period, double phase,
                   Envelope envelope, std::string description)
      : a_(amplitude),
        angle_(angle),
        centre_(centre),
        omega_(2.0 * M_PI / period),
        phase_(phase),
        envelope_(envelope),
        description_(std::move(description)) {}

  RigidState<Dim> at(double t) const override {
    double e, de, dde;
    envelope_.at(t, e, de, dde);
    // sin(phase) is subtracted so that the wall starts where it was generated (d(0) = 0) for any phase; without
    // it a wall with a phase and no ramp would jump by A sin(phase) in the first step.
    const double s = std::sin(omega_ * t + phase_), c = std::cos(omega_ * t + phase_);
    const double s0 = std::sin(phase_);
    const double f = e * (s - s0);
    const double df = de * (s - s0) + e * omega_ * c;
    const double ddf = dde * (s - s0) + 2.0 * de * omega_ * c - e * omega_ * omega_ * s;
    RigidState<Dim> state;
    state.centre = centre_;
    state.displacement = f * a_;
    state.velocity = df * a_;
    state.acceleration = ddf * a_;
    state.angle = f * angle_;
    state.angular_velocity = df * angle_;
    state.angular_acceleration = ddf * angle_;
    return state;
  }
  std::string describe() const override { return description_; }

 private:
  Vec<Dim> a_;
  double angle_;
  Vec<Dim> centre_;
  double omega_, phase_;
  Envelope envelope_;
  std::string description_;
};

/// Goring's solitary-wave paddle: the ODE is integrated once (RK4) onto a table, then interpolated.
template <int Dim>
class SolitaryMotion : public PrescribedMotion<Dim> {
 public:
  SolitaryMotion(double height, double depth, double gravity) : h_(height), d_(depth) {
    c_ = std::sqrt(gravity * (depth + height));
    k_ = std::sqrt(3.0 * height / (4.0 * depth * depth * depth));
    t0_ = 4.0 / (k_ * c_);
    const double t_end = 2.0 * t0_ + 2.0 / (k_ * c_);
    const int n = 20000;
    dt_ = t_end / n;
    x_.assign(n + 1, 0.0);
    for (int i = 0; i < n; ++i) {
      const double t = i * dt_, x = x_[i];
      const double k1 = rate(x, t), k2 = rate(x + 0.5 * dt_ * k1, t + 0.5 * dt_);
      const double k3 = rate(x + 0.5 * dt_ * k2, t + 0.5 * dt_), k4 = rate(x + dt_ * k3, t + dt_);
      x_[i + 1] = x + dt_ / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }

  RigidState<Dim> at(double t) const override {
    RigidState<Dim> s;
    const double x = position(t);
    const double v = rate(x, t);
    const double delta = 1e-3 / (k_ * c_);
    const double a = (rate(position(t + delta), t + delta) - rate(position(t - delta), t - delta)) / (2.0 * delta);
    s.displacement[0] = x;
    s.velocity[0] = v;
    s.acceleration[0] = t > delta ? a : 0.0;
    return s;
  }
  std::string describe() const override {
    std::ostringstream d;
    d << "solitary wave paddle (Goring), H = " << h_ << " m, d = " << d_ << " m, c = " << c_ << " m/s, stroke "
      << x_.back() << " m";
    return d.str();
  }

 private:
  double eta(double x, double t) const {
    const double s = 1.0 / std::cosh(k_ * (c_ * (t - t0_) - x));
    return h_ * s * s;
  }
  double rate(double x, double t) const {
    const double e = eta(x, t);
    return c_ * e / (d_ + e);
  }
  double position(double t) const {
    if (t <= 0.0) return 0.0;
    const double s = t / dt_;
    const auto i = static_cast<std::size_t>(s);
    if (i + 1 >= x_.size()) return x_.back();
    const double f = s - static_cast<double>(i);
    return (1.0 - f) * x_[i] + f * x_[i + 1];
  }

  double h_, d_, c_, k_, t0_, dt_;
  std::vector<double> x_;
};

/// Displacement (and angle) from a CSV time series, linearly interpolated. The table is shared by every block that
/// names the same file.
template <int Dim>
class TimeSeriesMotion : public PrescribedMotion<Dim> {
 public:
  TimeSeriesMotion(std::shared_ptr<const TimeSeriesTable> table, const Vec<Dim>& centre, std::string file)
      : table_(std::move(table)), centre_(centre), file_(std::move(file)) {
    const auto& t = table_->time;
    spacing_ = t.back() - t.front();
    for (std::size_t i = 1; i < t.size(); ++i) spacing_ = std::min(spacing_, t[i] - t[i - 1]);
  }

  RigidState<Dim> at(double t) const override {
    RigidState<Dim> s;
    s.centre = centre_;
    const double h = 0.5 * spacing_;
    Vec<Dim> dm, d0, dp;
    double am, a0, ap;
    sample(t - h, dm, am);
    sample(t, d0, a0);
    sample(t + h, dp, ap);
    s.displacement = d0;
    s.velocity = (dp - dm) / (2.0 * h);
    s.acceleration = (dp - 2.0 * d0 + dm) / (h * h);
    s.angle = a0;
    s.angular_velocity = (ap - am) / (2.0 * h);
    s.angular_acceleration = (ap - 2.0 * a0 + am) / (h * h);
    return s;
  }
  std::string describe() const override { return "time series from " + file_; }

 private:
  Vec<Dim> row(std::size_t i) const {
    Vec<Dim> d;
    for (int k = 0; k < Dim; ++k) d[k] = table_->displacement[i * Dim + static_cast<std::size_t>(k)];
    return d;
  }
  void sample(double t, Vec<Dim>& d, double& angle) const {
    const auto& times = table_->time;
    if (t <= times.front()) {
      d = row(0);
      angle = table_->angle.front();
      return;
    }
    if (t >= times.back()) {
      d = row(times.size() - 1);
      angle = table_->angle.back();
      return;
    }
    const auto hi = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const std::size_t lo = hi - 1;
    const double f = (t - times[lo]) / (times[hi] - times[lo]);
    d = (1.0 - f) * row(lo) + f * row(hi);
    angle = (1.0 - f) * table_->angle[lo] + f * table_->angle[hi];
  }

  std::shared_ptr<const TimeSeriesTable> table_;
  Vec<Dim> centre_;
  std::string file_;
  double spacing_ = 1.0;
};

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

TimeSeriesTable parse_time_series(const std::string& text, const std::string& path, int dimension) {
  const std::string columns = "time,dx,dy" + std::string(dimension == 3 ? ",dz" : "") + "[,theta]";
  const std::size_t min_cells = 1 + static_cast<std::size_t>(dimension), max_cells = min_cells + 1;
  TimeSeriesTable table;
  table.dimension = dimension;
  std::size_t row = 0, begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    if (++row == 1 || trimmed(line).empty()) continue;  // the header, and blank lines
    const std::string at = shown(path, 200) + ":" + std::to_string(row) + ": ";
    std::vector<double> values;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      const std::string cell =
          trimmed(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
      // One cell past the widest row is enough to refuse: a line of a million cells is not split any further.
      if (values.size() == max_cells)
        throw InputError(at + "more than " + std::to_string(max_cells) + " values; expected " + columns);
      double v = 0.0;
      if (!parse_decimal(cell, v))
        throw InputError(at + "'" + shown(cell) + "' is not a number (decimal notation, e.g. 0.01 or 1e-3)");
      values.push_back(v);
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    if (values.size() < min_cells) throw InputError(at + "expected " + columns);
    if (!table.time.empty() && !(values[0] > table.time.back())) throw InputError(at + "times must increase");
    table.time.push_back(values[0]);
    for (std::size_t k = 1; k < min_cells; ++k) table.displacement.push_back(values[k]);
    table.angle.push_back(values.size() == max_cells ? values.back() : 0.0);
  }
  if (table.time.size() < 2)
    throw InputError(shown(path, 200) + ": the time series needs at least two rows after its header (" + columns + ")");
  return table;
}

std::shared_ptr<const TimeSeriesTable> TimeSeriesFiles::get(const std::string& path, int dimension,
                                                            const std::string& at) {
  // One file under several spellings (./a.csv, a.csv) is still one file.
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(path, ec).string() + "|" + std::to_string(dimension);
  const auto found = tables_.find(ec ? path : key);
  if (found != tables_.end()) return found->second;
  std::string text;
  try {
    text = read_limited_file(path, std::min(time_series_file_limit, time_series_total_limit - bytes_), "time series");
  } catch (const InputError& e) {
    if (bytes_ > 0 && time_series_total_limit - bytes_ < time_series_file_limit &&
        std::string(e.what()).find("larger than the limit") != std::string::npos)
      throw InputError(at + ": the time-series files of this case together exceed the limit of " +
                       format_bytes(time_series_total_limit) + " (docs/usage.md, \"Limits\")");
    throw InputError(at + ": " + e.what());
  }
  bytes_ += text.size();
  auto table = std::make_shared<const TimeSeriesTable>(parse_time_series(text, path, dimension));
  tables_.emplace(ec ? path : key, table);
  return table;
}

template <int Dim>
std::unique_ptr<PrescribedMotion<Dim>> make_motion(const MotionSpec& spec, const std::string& source,
                                                   TimeSeriesFiles* files) {
  const std::string at = source + ":" + std::to_string(spec.line) + ": motion";
  Envelope envelope{spec.ramp, spec.stop, spec.period};
  if (spec.type == "constant") return std::make_unique<ConstantMotion<Dim>>(to_vec<Dim>(spec.velocity));
  if (spec.type == "sinusoidal") {
    std::ostringstream d;
    d << "sinusoidal, period " << spec.period << " s";
    return std::make_unique<SinusoidalMotion<Dim>>(to_vec<Dim>(spec.amplitude), spec.angle_amplitude,
                                                   to_vec<Dim>(spec.centre), spec.period, spec.phase, envelope,
                                                   d.str());
  }
  if (spec.type == "piston") {
    double k = 0.0;
    const double stroke = piston_stroke(spec.wave_height, spec.period, spec.depth, spec.gravity, &k);
    Vec<Dim> amplitude = Vec<Dim>::Zero();
    amplitude[0] = 0.5 * stroke;
    std::ostringstream d;
    d << "piston wavemaker (Biesel), H = " << spec.wave_height << " m, T = " << spec.period << " s, h = " << spec.depth
      << " m: k = " << k << " 1/m, wavelength " << 2.0 * M_PI / k << " m, stroke " << stroke << " m";
    return std::make_unique<SinusoidalMotion<Dim>>(amplitude, 0.0, Vec<Dim>::Zero(), spec.period, 0.0, envelope,
                                                   d.str());
  }
  if (spec.type == "solitary") return std::make_unique<SolitaryMotion<Dim>>(spec.wave_height, spec.depth, spec.gravity);
  if (spec.type == "time_series") {
    TimeSeriesFiles own;
    const auto table = (files ? files : &own)->get(spec.file, Dim, at);
    return std::make_unique<TimeSeriesMotion<Dim>>(table, to_vec<Dim>(spec.centre), spec.file);
  }
  return nullptr;
}

template struct RigidState<2>;
template struct RigidState<3>;
template std::unique_ptr<PrescribedMotion<2>> make_motion<2>(const MotionSpec&, const std::string&, TimeSeriesFiles*);
template std::unique_ptr<PrescribedMotion<3>> make_motion<3>(const MotionSpec&, const std::string&, TimeSeriesFiles*);

}  // namespace isph
