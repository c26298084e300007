#pragma once
// A fully resolved case: every key of the case-file schema (docs/case-files.md) with its value or default.
// Produced by read_case(), printed at start and saved as out/<name>/config.yaml by case_to_yaml().
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "motion/prescribed_motion.hpp"

namespace isph {

struct GeometryBlock {
  enum class Type { fluid_box, wall_box, tank, wall_polyline };
  Type type = Type::fluid_box;
  std::vector<double> min, max;             ///< corners of the box (for a tank: of its interior); polyline: its bounds
  std::vector<std::vector<double>> points;  ///< wall_polyline (2D): vertices, solid on `side` of the direction
  std::string side = "right";               ///< wall_polyline: side of the polyline the solid lies on
  std::vector<double> velocity;             ///< fluid_box: initial velocity
  /// fluid_box: optional sinusoidal free surface, top at max[up] + amplitude cos(2 pi x / wavelength + phase)
  bool has_surface_wave = false;
  double wave_amplitude = 0.0, wave_length = 1.0, wave_phase = 0.0;
  /// ... and the particles carry the linear-theory velocity of that wave travelling towards +x (else at rest)
  bool wave_progressive = false;
  int layers = 0;                     ///< tank: wall thickness in particle layers (0: enough for full support)
  bool open_top = false;              ///< tank: no wall on the top face (the +y face in 2D, +z in 3D)
  std::string group;                  ///< wall blocks: name of the wall group (forces, motion)
  std::vector<double> wall_velocity;  ///< wall blocks: prescribed constant velocity (moving wall if non-zero)
  MotionSpec motion;                  ///< wall blocks: prescribed motion (type none: fixed)
  int line = 0;                       ///< line in the case file, for messages
};

struct Probe {
  std::string name;
  std::vector<double> position;  ///< in the frame of `group` at t = 0 when a group is given
  std::string group;             ///< empty: fixed in space; else the probe moves with this wall group
  int line = 0;                  ///< line in the case file, for messages
};

struct Gauge {
  std::string name;
  double x = 0.0;  ///< horizontal position (2D); in 3D the gauge is at (x, y)
  double y = 0.0;
  /// Which crossing of the surface the gauge reports (src/probes/wave_gauges.hpp): "top", the highest one
  /// (airborne fluid included), or "column", the top of the water column standing on the bed.
  std::string mode = "top";
  std::string group;  ///< empty: fixed in space; else the gauge moves (and tilts) with this wall group
  int line = 0;       ///< line in the case file, for messages
};

struct Case {
  std::string source;  ///< path of the case file
  std::string name;
  int dimension = 2;
  std::string scheme = "isph";  ///< isph | wcsph | riemann
  double particle_spacing = 0.0;
  std::string particle_spacing_at;  ///< "file:line" of the particle_spacing key, for messages

  struct Kernel {
    std::string type = "wendland_c2";
    double h_over_dx = 1.3;
  } kernel;

  struct Fluid {
    double density = 1000.0;
    double viscosity = 1.0e-6;  ///< kinematic, m^2/s
  } fluid;

  std::vector<double> gravity;
  std::vector<double> body_force;
  std::vector<int> periodic;  ///< per axis: 1 if periodic (the domain box gives the period)

  struct Time {
    double end = 0.0;
    double output_interval = 0.0;
    double cfl = 0.25;              ///< C_u in dt <= C_u h / max|u|
    double viscous_number = 0.125;  ///< C_nu in dt <= C_nu h^2 / nu
    double force_number = 0.125;    ///< C_f in dt <= C_f sqrt(h / max|f|) (docs/theory.md: why not 0.25)
    double dt_max = 0.0;            ///< 0: no cap
    double dt_min = 1.0e-9;         ///< a time step below this stops the run
  } time;

  struct FreeSurface {
    /// Lee et al. (2008) propose 1.5 (2D) and 2.4 (3D); tests/test_free_surface.cpp checks that these lie between
    /// what the outermost particle row and the second row of a regular lattice give with the default kernel
    /// (Wendland C2, h/dx = 1.3).
    static double default_threshold(int dimension) { return dimension == 2 ? 1.5 : 2.4; }
    double threshold = default_threshold(2);  ///< div(r) below this flags a surface particle
    bool scan = true;                         ///< Marrone et al. (2010) umbrella scan after the div(r) test
    double surface_offset = 0.5;              ///< depth of a surface particle's centre below the free surface, in dx
  } free_surface;

  struct PressureSolver {
    double rtol = 1.0e-8;
    double atol = 1.0e-50;
    int max_iterations = 1000;
    /// Steps one BoomerAMG hierarchy serves before it is rebuilt (1: every step); see PressureSolver.
    int reuse_preconditioner = 5;
    /// alpha of the density-invariance source alpha rho0 (C_i / C0 - 1) / dt^2 (Asai et al. 2012)
    double density_relaxation = 0.05;
    /// the density-invariance source in the surface band (fluid particles with a surface neighbour):
    /// "compression" (where C_i > C0 only) or "none"
    std::string surface_band = "none";
    /// the drift's nonlinear remainder of the kernel sum, predicted and cancelled in the source (isph_scheme.cpp)
    bool drift_remainder = false;
  } pressure_solver;

  struct Collision {
    bool enabled = true;       ///< default: on for ISPH; the weakly compressible schemes do not use it
    double distance = 0.8;     ///< pairs closer than this (in dx) that approach each other collide
    double restitution = 0.2;  ///< restitution coefficient of a collision
  } collision;

  struct Shifting {
    bool enabled = true;
    double coefficient = 2.0;         ///< A in D = A h |u| dt
    double max_shift = 0.1;           ///< cap on a shift per step, in units of dx
    double tensile_correction = 0.2;  ///< R of Lind et al.'s tensile term (0 disables)
    /// f in D_i = A h max(|u_i|, f U) dt, U the fluid's largest speed: the slowest particles are shifted as if
    /// they moved at f U (0, the default: Skillen et al.'s D = A h |u_i| dt)
    double speed_floor = 0.0;
    /// where u is carried to the shifted position by u += (dr . grad) u: "interior" (particles without wall
    /// neighbours), "all" or "none"
    std::string velocity_correction = "interior";
    /// what a free-surface particle itself gets: "tangential" (the shift with its normal part removed, as its
    /// neighbours get) or "none" (it stays where the flow puts it)
    std::string free_surface = "tangential";
  } shifting;

  struct Wcsph {
    std::string equation_of_state = "tait";  ///< tait | linear
    double sound_speed = 0.0;                ///< c0; 0: 10 x the expected maximum speed
    double expected_max_speed = 0.0;         ///< 0: sqrt(2 g H) from the fluid's height
    double artificial_viscosity = 0.02;      ///< alpha in (1-18)
    bool laminar_viscosity = true;
    bool density_diffusion = true;
    double density_diffusion_coefficient = 0.1;  ///< delta in delta-SPH
    double acoustic_cfl = 0.25;
  } wcsph;

  /// The Riemann-SPH scheme's own keys; it shares the equation of state, sound speed, laminar viscosity and
  /// acoustic CFL of the `wcsph` section.
  struct Riemann {
    std::string limiter = "low_dissipation";  ///< low_dissipation (Zhang et al. 2017) | none (full Roe dissipation)
    double limiter_coefficient = 3.0;         ///< eta of the low-dissipation limiter
    bool hydrostatic_reconstruction = true;   ///< left and right states taken to the pair midpoint with rho g
  } riemann;

  struct Neighbours {
    int reorder_interval = 10;  ///< steps between reorderings of the particles by cell
  } neighbours;

  struct Domain {
    std::vector<double> min, max;  ///< particles must stay inside; default: geometry bounds plus a margin
    bool given = false;
    std::string at;                ///< "file:line" of domain.min, for messages
    std::string outside = "stop";  ///< a fluid particle leaving the domain: stop the run, or delete it and go on
  } domain;

  struct Output {
    bool frames = true;
    double probe_interval = 0.0;  ///< 0: every step
  } output;

  std::vector<GeometryBlock> geometry;
  std::vector<Probe> probes;
  std::vector<Gauge> gauges;

  /// Smoothing length h = h_over_dx * particle_spacing.
  double h() const { return kernel.h_over_dx * particle_spacing; }
};

/// One `--set key.path=value` override from the command line.
struct Override {
  std::string path;
  std::string value;
};

/// Size limit of a case file (docs/usage.md, "Limits"). The largest case in cases/ is 3 KB, and 1 MiB holds 25 000
/// probes; yaml-cpp holds over 100 bytes per byte of such a file, and a full 1 MiB of probes is read and checked in
/// about 2 s and 140 MB (tests/integration/hostile_input.sh measures it), where the 30 MB file of the issue took
/// 70 s and 4.7 GB.
constexpr std::size_t case_file_limit = std::size_t{1} << 20;

/// Read and validate a case file, applying overrides first. Throws InputError naming file:line, key and value.
Case read_case(const std::string& path, const std::vector<Override>& overrides = {});

/// Parse a case from YAML text (the case file's content); `source` names it in messages.
Case read_case_text(const std::string& text, const std::string& source, const std::vector<Override>& overrides = {});

/// The resolved configuration as YAML (every key, defaults filled in): printed at start and saved as config.yaml.
std::string case_to_yaml(const Case& c);

}  // namespace isph
