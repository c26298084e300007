// The declared keys of the case-file sections (case_keys.hpp): one declaration each, read, written and
// documented from declare_keys() below.
#include "case/case_keys.hpp"

#include <cstdio>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace isph {

namespace {

/// Name, meaning and (for keys whose default is a rule) the default as the docs state it.
struct Key {
  const char* section;
  const char* name;
  const char* meaning;
  const char* default_text = nullptr;
};

/// The values a number accepts.
struct Allowed {
  enum class Kind { any, positive, non_negative, range };
  Kind kind = Kind::any;
  double lo = 0.0, hi = 0.0;
  bool required = false;
  std::string note;   ///< what the boundary value means, for the message (e.g. "0 means no cap")
  std::string shown;  ///< the docs' text for a range whose bound depends on another key ("[0, `dimension`]")

  static Allowed positive() { return make(Kind::positive); }
  static Allowed required_positive() {
    Allowed a = make(Kind::positive);
    a.required = true;
    return a;
  }
  static Allowed non_negative(std::string note = "") {
    Allowed a = make(Kind::non_negative);
    a.note = std::move(note);
    return a;
  }
  static Allowed range(double lo, double hi) {
    Allowed a = make(Kind::range);
    a.lo = lo;
    a.hi = hi;
    return a;
  }

 private:
  static Allowed make(Kind kind) {
    Allowed a;
    a.kind = kind;
    return a;
  }
};

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  // 1e-06 -> 1e-6: as a person would write it.
  for (const char* zero : {"e-0", "e+0"}) {
    const auto at = s.find(zero);
    if (at != std::string::npos) s.erase(at + 2, 1);
  }
  return s;
}

std::string allowed_text(const Allowed& a) {
  if (!a.shown.empty()) return a.shown;
  switch (a.kind) {
    case Allowed::Kind::positive:
      return "> 0";
    case Allowed::Kind::non_negative:
      return ">= 0";
    case Allowed::Kind::range:
      return "[" + format_number(a.lo) + ", " + format_number(a.hi) + "]";
    default:
      return "";
  }
}

std::string full_key(const Key& k) { return std::string(k.section) + "." + k.name; }

constexpr std::int64_t int_max = std::numeric_limits<int>::max();

/// free_surface.threshold accepts [0, dimension]: div(r) lies between 0 (an isolated particle) and the dimension.
Allowed threshold_range(int dimension) {
  Allowed a = Allowed::range(0.0, static_cast<double>(dimension));
  a.shown = "[0, `dimension`]";
  return a;
}

// ---------------------------------------------------------------------------------------------------------------
// The table. Order matters twice: it is the order of config.yaml, and a rule for a default (fallback()) may use
// keys declared before it.
// ---------------------------------------------------------------------------------------------------------------
template <class V>
void declare_keys(V& v, Case& c) {
  v.choice({"kernel", "type",
            "Smoothing kernel W(r, h) (`src/kernels/kernel.hpp`). `wendland_c2`: Wendland (1995) C2, W = a_d (1 - "
            "q/2)^4 (2q + 1), support 2h. `cubic_spline`: the cubic B-spline (Monaghan & Lattanzio 1985), support "
            "2h. `quintic_spline`: the quintic spline of Morris, Fox & Zhu (1997), support 3h. Here q = r/h."},
           c.kernel.type, {"wendland_c2", "cubic_spline", "quintic_spline"});
  v.number({"kernel", "h_over_dx",
            "Smoothing length as a multiple of the spacing: h = `h_over_dx` × `particle_spacing`. Below 1 a "
            "particle has too few neighbours for any SPH operator; above 3 the cost grows with no gain."},
           c.kernel.h_over_dx, Allowed::range(1.0, 3.0));

  v.number({"fluid", "density", "Reference density rho0 (kg/m^3). Every particle starts at this density."},
           c.fluid.density, Allowed::positive());
  v.number({"fluid", "viscosity",
            "Kinematic viscosity nu (m^2/s), used by the laminar viscous term of Morris et al. (1997) (book eq. "
            "1-7). 0 switches the viscous term and its time-step limit off."},
           c.fluid.viscosity, Allowed::non_negative());

  v.number({"time", "end", "End time of the run (s). The run starts at t = 0."}, c.time.end,
           Allowed::required_positive());
  v.fallback(c.time.output_interval, c.time.end / 50.0);
  v.number({"time", "output_interval",
            "Interval between frames (s). Frames are written at t = 0, at every multiple of the interval and at "
            "`time.end`.",
            "`time.end / 50`"},
           c.time.output_interval, Allowed::positive());
  v.number({"time", "cfl", "C_u in dt <= C_u h / max\\|u\\|."}, c.time.cfl, Allowed::range(1e-6, 1.0));
  v.number({"time", "viscous_number", "C_nu in dt <= C_nu h^2 / nu."}, c.time.viscous_number,
           Allowed::range(1e-6, 0.5));
  v.number({"time", "force_number",
            "C_f in dt <= C_f sqrt(h / \\|f\\|). The limit that sets dt in gentle waves: the wavemaker's height "
            "at 2-4 wavelengths is -17 to -25% at 0.25 and -5 to -6% at 0.125 (docs/theory.md)."},
           c.time.force_number, Allowed::range(1e-6, 1.0));
  v.number({"time", "dt_max", "Upper bound on the time step (s). 0 means no bound."}, c.time.dt_max,
           Allowed::non_negative("0 means no cap"));
  v.number({"time", "dt_min",
            "If the chosen time step falls below this (s), the run stops with \"run failed\" (exit status 1). A "
            "collapsing time step means the flow is blowing up."},
           c.time.dt_min, Allowed::positive());

  v.fallback(c.free_surface.threshold, Case::FreeSurface::default_threshold(c.dimension));
  v.number({"free_surface", "threshold",
            "Threshold on div(r) for stage 1. The defaults are the values Lee et al. (2008) propose.",
            "`1.5` (2D), `2.4` (3D)"},
           c.free_surface.threshold, threshold_range(c.dimension));
  v.boolean(
      {"free_surface", "scan", "Whether to run the umbrella scan of Marrone et al. (2010) after the div(r) test."},
      c.free_surface.scan);
  v.number({"free_surface", "surface_offset",
            "Depth of a surface particle's centre below the free surface, in units of dx: a particle stands for a "
            "volume dx^dim, so the surface of the water lies half a spacing above the top particles. The ISPH "
            "scheme gives a surface particle the pressure at that depth, rho0 d (g - a) . (-n), with a its "
            "acceleration and n the outward normal, so that p = 0 holds on the surface itself (docs/theory.md); "
            "0 puts p = 0 on the particle centres."},
           c.free_surface.surface_offset, Allowed::range(0.0, 1.0));

  v.number({"pressure_solver", "rtol", "Relative tolerance of the KSP (PETSc `rtol`)."}, c.pressure_solver.rtol,
           Allowed::range(1e-15, 0.1));
  v.number({"pressure_solver", "atol", "Absolute tolerance of the KSP (PETSc `atol`). The default makes it inactive."},
           c.pressure_solver.atol, Allowed::non_negative());
  v.integer({"pressure_solver", "max_iterations", "Maximum number of KSP iterations (PETSc `max_it`)."},
            c.pressure_solver.max_iterations, 1, 1000000);
  v.integer({"pressure_solver", "reuse_preconditioner",
             "Steps one BoomerAMG hierarchy serves before it is rebuilt; 1 rebuilds it every step. It is also "
             "rebuilt after every reorder of the particles, every frame, when the number of unknowns changes, when a "
             "solve takes more than 1.5 x + 2 the iterations of the first solve after the last rebuild, and before "
             "giving up on a solve that did not converge (`solvers/pressure_solver.hpp`). The converged pressure "
             "meets the same tolerance either way; the default was chosen by measurement "
             "([benchmarks.md](benchmarks.md))."},
            c.pressure_solver.reuse_preconditioner, 1, 1000);
  v.number({"pressure_solver", "density_relaxation",
            "alpha of the density-invariance source added to the divergence source of the pressure equation, "
            "alpha rho0 (C_i / C0 - 1) / dt^2 (Asai et al. 2012), with C_i the kernel sum of a particle and C0 its "
            "value on the undisturbed lattice: a particle set that has drifted from uniform volume is pushed back "
            "towards it, a fraction alpha of the error per step. Applied in both directions to particles whose "
            "support holds no surface particle, and in the surface band as `pressure_solver.surface_band` says; "
            "0 turns it off."},
           c.pressure_solver.density_relaxation, Allowed::range(0.0, 1.0));
  v.choice({"pressure_solver", "surface_band",
            "The density-invariance source in the surface band, the fluid particles with a free-surface particle "
            "in their support, whose kernel sum the surface truncates. `compression`: the source acts where "
            "C_i > C0, which the truncation cannot cause, so such a particle is compressed for certain; "
            "`none` (the default): no source in the band. With `none` the surface layer compacts (no other term "
            "holds its spacing): a periodic progressive wave's mean level sinks 0.33 dx (mean after 1 s of a 12 s "
            "run), and a piston wave loses 17-25% of its height over four wavelengths against 6-13% with "
            "`compression`; "
            "`compression` makes a standing wave grow twice as fast and a dam break's particles diverge faster "
            "between runs, so it is not the default (docs/theory.md, \"The surface band\")."},
           c.pressure_solver.surface_band, {"compression", "none"});
  v.boolean({"pressure_solver", "drift_remainder",
             "Add to the source what the step's drift would compact beyond its linear term: each interior "
             "particle's kernel sum after moving its pairs by dt u*, minus its value and first-order change, so "
             "that the projected velocity expands the fluid by what the straight-line drift compresses it (second "
             "order in dt). Off by default: it cuts the compaction without the density source (+1.9% to +0.5% in "
             "11.5 s of standing wave) but the waves grow faster with it (docs/theory.md, \"The drift's "
             "remainder\")."},
            c.pressure_solver.drift_remainder);

  // The weakly compressible schemes (wcsph and riemann) share the equation of state, the sound speed, the laminar
  // viscosity and the acoustic time-step limit; artificial viscosity and delta-SPH are WCSPH's own dissipation.
  v.choice({"wcsph", "equation_of_state",
            "Equation of state (book eq. 1-1), with gamma = 7 for Tait. Both weakly compressible schemes (`wcsph`, "
            "`riemann`)."},
           c.wcsph.equation_of_state, {"tait", "linear"});
  v.number({"wcsph", "sound_speed",
            "Numerical speed of sound c0 (m/s). 0 means 10 × `expected_max_speed`, which keeps density variations "
            "near 1%. Both weakly compressible schemes."},
           c.wcsph.sound_speed, Allowed::non_negative("0: 10 x the expected maximum speed"));
  v.number({"wcsph", "expected_max_speed",
            "Expected largest flow speed U (m/s), used only to set c0. 0 means sqrt(2 \\|g\\| H), where H is the "
            "vertical extent of the initial fluid (at least dx); without gravity, the largest speed the case imposes "
            "(initial fluid and wall velocities, and \\|f\\| H^2 / (8 nu) for a body force f), and an error if there "
            "is none. Both weakly compressible schemes."},
           c.wcsph.expected_max_speed, Allowed::non_negative("0: sqrt(2 g H)"));
  v.number({"wcsph", "artificial_viscosity", "alpha of Monaghan's artificial viscosity (book eq. 1-18). WCSPH only."},
           c.wcsph.artificial_viscosity, Allowed::range(0.0, 2.0));
  v.boolean({"wcsph", "laminar_viscosity",
             "Whether to include the laminar viscous term with `fluid.viscosity`. The viscous time-step limit "
             "applies either way. Both weakly compressible schemes."},
            c.wcsph.laminar_viscosity);
  v.boolean({"wcsph", "density_diffusion",
             "Whether to add the delta-SPH density diffusion term to the continuity equation. WCSPH only."},
            c.wcsph.density_diffusion);
  v.number({"wcsph", "density_diffusion_coefficient", "delta of delta-SPH. WCSPH only."},
           c.wcsph.density_diffusion_coefficient, Allowed::range(0.0, 1.0));
  v.number({"wcsph", "acoustic_cfl", "C_c in dt <= C_c h / (c0 + max\\|u\\|). Both weakly compressible schemes."},
           c.wcsph.acoustic_cfl, Allowed::range(1e-6, 1.0));

  v.choice({"riemann", "limiter",
            "Dissipation of the pair Riemann solver in the momentum equation (`src/operators/riemann_solver.hpp`). "
            "`low_dissipation`: the limiter of Zhang, Hu & Adams (2017), beta = min(eta max(U_L - U_R, 0) / c, 1), "
            "none where a pair separates. `none`: the full linearised (Roe) dissipation, beta = 1."},
           c.riemann.limiter, {"low_dissipation", "none"});
  v.number({"riemann", "limiter_coefficient",
            "eta of the low-dissipation limiter (Zhang et al. 2017 use 3). 0 removes the pressure dissipation."},
           c.riemann.limiter_coefficient, Allowed::range(0.0, 1000.0));
  v.boolean({"riemann", "hydrostatic_reconstruction",
             "Whether the left and right states of a pair are taken to its midpoint with the hydrostatic gradient "
             "(rho g, and rho (g - a_w) towards a wall), so that still water has no pressure jump to dissipate. "
             "Without it the continuity dissipation diffuses the hydrostatic stratification away."},
            c.riemann.hydrostatic_reconstruction);

  v.fallback(c.collision.enabled, c.scheme == "isph");
  v.boolean({"collision", "enabled", "Whether the collision model is applied.",
             "`true` with `scheme: isph`, `false` with `wcsph` and `riemann` (which do not apply it)"},
            c.collision.enabled);
  v.number({"collision", "distance", "d_c in units of dx. A pair closer than this that is approaching collides."},
           c.collision.distance, Allowed::range(0.0, 1.0));
  v.number({"collision", "restitution", "Restitution coefficient e."}, c.collision.restitution,
           Allowed::range(0.0, 1.0));

  v.boolean({"shifting", "enabled", "Whether to shift particles (ISPH only)."}, c.shifting.enabled);
  v.number({"shifting", "coefficient", "A in D = A h \\|u\\| dt."}, c.shifting.coefficient, Allowed::range(0.0, 100.0));
  v.number({"shifting", "max_shift", "Cap on the shift of one particle in one step, in units of dx."},
           c.shifting.max_shift, Allowed::range(0.0, 0.5));
  v.number({"shifting", "tensile_correction", "R of Lind et al.'s tensile-instability term. 0 disables the term."},
           c.shifting.tensile_correction, Allowed::range(0.0, 1.0));
  v.number({"shifting", "speed_floor",
            "f in D_i = A h max(\\|u_i\\|, f U) dt, U the largest fluid speed of the step: fluid that moves slowly "
            "while it is strained (the foot of a collapsing column) is shifted as if it moved at f U. 0 gives "
            "D = A h \\|u_i\\| dt (Skillen et al. 2013); 1 gives A C_u h^2 per step when the CFL limit sets dt "
            "(Lind et al.'s fixed D). 0.3 cuts a dam break's collisions fourfold but makes the run far more "
            "sensitive to round-off (docs/theory.md, \"The shifting speed floor\")."},
           c.shifting.speed_floor, Allowed::range(0.0, 1.0));
  v.choice({"shifting", "velocity_correction",
            "Which shifted particles carry their velocity to the new position by the Taylor step "
            "u += (dr . grad) u: those without wall neighbours (`interior`), every one (`all`) or none (`none`). "
            "Next to a wall the one-sided gradient puts its noise into the next pressure (docs/theory.md)."},
           c.shifting.velocity_correction, {"interior", "all", "none"});
  v.choice({"shifting", "free_surface",
            "What the free-surface particles themselves get: the shift with its part along the surface normal "
            "removed (`tangential`, Lind et al. 2012, as their neighbours get) or no shift (`none`). `none` "
            "halves the growth of a progressive wave and stops that of a standing wave; violent flows collide "
            "more (docs/theory.md)."},
           c.shifting.free_surface, {"tangential", "none"});

  v.integer({"neighbours", "reorder_interval",
             "Every this many steps (counting from step 0), the particles are sorted by cell for memory locality. 0 "
             "disables reordering. This changes the order of the rows in the frames, never the particle ids."},
            c.neighbours.reorder_interval, 0, int_max);

  v.choice({"domain", "outside",
            "What a fluid particle leaving the domain does: stop the run (exit status 1, with a diagnostic frame), "
            "or be deleted while the run goes on (counted on stderr and in `summary.json`)."},
           c.domain.outside, {"stop", "delete"});

  v.boolean({"output", "frames",
             "Whether to write the HDF5 frames and `particles.xmf`. With `false`, only `config.yaml`, `probes.csv`, "
             "`log.csv` and `summary.json` are written. Diagnostic frames after a failure are written either way."},
            c.output.frames);
  v.number({"output", "probe_interval",
            "Minimum interval between probe and gauge samples (s). 0 means every step. Probes and gauges are "
            "sampled at t = 0, then at the first step that ends at least `probe_interval` after the previous "
            "sample (so sample times are not multiples of the interval), and always at `time.end`."},
           c.output.probe_interval, Allowed::non_negative("0: every step"));
}

// ---------------------------------------------------------------------------------------------------------------
// The visitors.
// ---------------------------------------------------------------------------------------------------------------

/// Reads and checks every key; section readers are created on first use.
class Reader {
 public:
  Reader(YamlMapReader& root, std::map<std::string, YamlMapReader>& sections) : root_(root), sections_(sections) {}

  void number(const Key& k, double& value, const Allowed& a) {
    YamlMapReader& r = section(k);
    const double v = a.required ? r.require_double(k.name) : r.get_double(k.name, value);
    const std::string shown = format_number(v);
    switch (a.kind) {
      case Allowed::Kind::positive:
        if (!(v > 0.0)) r.fail(k.name, "value " + shown + " must be positive");
        break;
      case Allowed::Kind::non_negative:
        if (v < 0.0)
          r.fail(k.name, "value " + shown + " must not be negative" + (a.note.empty() ? "" : " (" + a.note + ")"));
        break;
      case Allowed::Kind::range:
        if (!(v >= a.lo && v <= a.hi))
          r.fail(k.name, "value " + shown + " is outside the accepted range [" + format_number(a.lo) + ", " +
                             format_number(a.hi) + "]");
        break;
      default:
        break;
    }
    value = v;
  }
  void integer(const Key& k, int& value, std::int64_t lo, std::int64_t hi) {
    value = static_cast<int>(section(k).get_int(k.name, value, lo, hi));
  }
  void boolean(const Key& k, bool& value) { value = section(k).get_bool(k.name, value); }
  void choice(const Key& k, std::string& value, const std::vector<std::string>& choices) {
    value = section(k).get_choice(k.name, value, choices);
  }
  template <class T>
  void fallback(T& member, T value) {
    member = value;
  }

 private:
  YamlMapReader& section(const Key& k) {
    auto it = sections_.find(k.section);
    if (it == sections_.end()) it = sections_.emplace(k.section, root_.map(k.section)).first;
    return it->second;
  }
  YamlMapReader& root_;
  std::map<std::string, YamlMapReader>& sections_;
};

/// Emits the keys of one section.
class Writer {
 public:
  Writer(const std::string& section, YAML::Emitter& e) : section_(section), e_(e) {}
  void number(const Key& k, double& value, const Allowed&) { emit(k, value); }
  void integer(const Key& k, int& value, std::int64_t, std::int64_t) { emit(k, value); }
  void boolean(const Key& k, bool& value) { emit(k, value); }
  void choice(const Key& k, std::string& value, const std::vector<std::string>&) { emit(k, value); }
  template <class T>
  void fallback(T&, T) {}

 private:
  template <class T>
  void emit(const Key& k, const T& value) {
    if (section_ == k.section) e_ << YAML::Key << k.name << YAML::Value << value;
  }
  const std::string& section_;
  YAML::Emitter& e_;
};

/// Collects the documentation rows (from a default Case, whose members hold the defaults).
class Documenter {
 public:
  void number(const Key& k, double& value, const Allowed& a) {
    std::string other;
    switch (a.kind) {
      case Allowed::Kind::range:
        other = format_number(value == a.hi ? a.lo : a.hi);
        break;
      case Allowed::Kind::positive:
        other = format_number(value > 0.0 ? 2.0 * value : 1.5);
        break;
      default:
        other = format_number(value + 0.5);
    }
    add(k, "number", a.required ? "**required**" : "`" + format_number(value) + "`", allowed_text(a), other);
  }
  void integer(const Key& k, int& value, std::int64_t lo, std::int64_t hi) {
    const std::string range =
        hi == int_max ? ">= " + std::to_string(lo) : "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    add(k, "integer", "`" + std::to_string(value) + "`", range, std::to_string(value == hi ? lo : value + 1));
  }
  void boolean(const Key& k, bool& value) {
    add(k, "boolean", value ? "`true`" : "`false`", "", value ? "false" : "true");
  }
  void choice(const Key& k, std::string& value, const std::vector<std::string>& choices) {
    std::string allowed;
    for (const auto& ch : choices) allowed += (allowed.empty() ? "`" : ", `") + ch + "`";
    add(k, "string", "`" + value + "`", allowed, choices.back() == value ? choices.front() : choices.back());
  }
  template <class T>
  void fallback(T&, T) {}

  std::vector<DeclaredKey> keys;

 private:
  void add(const Key& k, const char* type, std::string default_value, std::string allowed, std::string other) {
    keys.push_back({k.section, k.name, type, k.default_text ? k.default_text : std::move(default_value),
                    std::move(allowed), k.meaning, std::move(other)});
  }
};

/// Finds one key's value.
class ValueOf {
 public:
  explicit ValueOf(const std::string& path) : path_(path) {}
  void number(const Key& k, double& value, const Allowed&) {
    if (full_key(k) == path_) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", value);
      found = buf;
    }
  }
  void integer(const Key& k, int& value, std::int64_t, std::int64_t) {
    if (full_key(k) == path_) found = std::to_string(value);
  }
  void boolean(const Key& k, bool& value) {
    if (full_key(k) == path_) found = value ? "true" : "false";
  }
  void choice(const Key& k, std::string& value, const std::vector<std::string>&) {
    if (full_key(k) == path_) found = value;
  }
  template <class T>
  void fallback(T&, T) {}

  std::string found;

 private:
  const std::string& path_;
};

/// Finds one key's range.
class RangeOf {
 public:
  explicit RangeOf(const std::string& path) : path_(path) {}
  void number(const Key& k, double&, const Allowed& a) {
    if (full_key(k) == path_ && a.kind == Allowed::Kind::range) found = true, lo = a.lo, hi = a.hi;
  }
  void integer(const Key& k, int&, std::int64_t l, std::int64_t h) {
    if (full_key(k) == path_) found = true, lo = static_cast<double>(l), hi = static_cast<double>(h);
  }
  void boolean(const Key&, bool&) {}
  void choice(const Key&, std::string&, const std::vector<std::string>&) {}
  template <class T>
  void fallback(T&, T) {}

  bool found = false;
  double lo = 0.0, hi = 0.0;

 private:
  const std::string& path_;
};

}  // namespace

void read_declared_keys(YamlMapReader& root, Case& c, std::map<std::string, YamlMapReader>& sections) {
  Reader reader(root, sections);
  declare_keys(reader, c);
}

void write_declared_keys(const std::string& section, const Case& c, YAML::Emitter& e) {
  Writer writer(section, e);
  Case copy = c;  // the visitors take members by reference; the writer only reads them
  declare_keys(writer, copy);
}

std::vector<DeclaredKey> declared_keys() {
  Documenter documenter;
  Case defaults;
  declare_keys(documenter, defaults);
  return documenter.keys;
}

std::pair<double, double> declared_range(const std::string& path) {
  RangeOf range(path);
  Case defaults;
  declare_keys(range, defaults);
  ISPH_VERIFY(range.found, "'" << path << "' is not a declared key with a range");
  return {range.lo, range.hi};
}

std::string declared_key_value(const Case& c, const std::string& path) {
  ValueOf value(path);
  Case copy = c;
  declare_keys(value, copy);
  if (value.found.empty()) throw InputError("'" + path + "' is not a declared case-file key");
  return value.found;
}

}  // namespace isph
