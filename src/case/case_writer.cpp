// The resolved configuration, every key with its value or default, as YAML. This is what `isph run` prints at
// start and saves as out/<name>/config.yaml; feeding it back to `isph run` reproduces the run.
#include <yaml-cpp/yaml.h>

#include "case/case.hpp"

namespace isph {

namespace {

void emit_vector(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << x;
  e << YAML::EndSeq;
}

const char* block_type_name(GeometryBlock::Type t) {
  switch (t) {
    case GeometryBlock::Type::fluid_box:
      return "fluid_box";
    case GeometryBlock::Type::wall_box:
      return "wall_box";
    case GeometryBlock::Type::tank:
      return "tank";
    case GeometryBlock::Type::wall_polyline:
      return "wall_polyline";
  }
  return "";
}

}  // namespace

std::string case_to_yaml(const Case& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(15);  // enough to reproduce the run, short enough to read
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  e << YAML::Key << "dimension" << YAML::Value << c.dimension;
  e << YAML::Key << "scheme" << YAML::Value << c.scheme;
  e << YAML::Key << "particle_spacing" << YAML::Value << c.particle_spacing;
  e << YAML::Key << "kernel" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << c.kernel.type;
  e << YAML::Key << "h_over_dx" << YAML::Value << c.kernel.h_over_dx;
  e << YAML::EndMap;
  e << YAML::Key << "fluid" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "density" << YAML::Value << c.fluid.density;
  e << YAML::Key << "viscosity" << YAML::Value << c.fluid.viscosity;
  e << YAML::EndMap;
  e << YAML::Key << "gravity" << YAML::Value;
  emit_vector(e, c.gravity);
  e << YAML::Key << "body_force" << YAML::Value;
  emit_vector(e, c.body_force);
  e << YAML::Key << "periodic" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int flag : c.periodic) e << (flag != 0);
  e << YAML::EndSeq;
  e << YAML::Key << "time" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "end" << YAML::Value << c.time.end;
  e << YAML::Key << "output_interval" << YAML::Value << c.time.output_interval;
  e << YAML::Key << "cfl" << YAML::Value << c.time.cfl;
  e << YAML::Key << "viscous_number" << YAML::Value << c.time.viscous_number;
  e << YAML::Key << "force_number" << YAML::Value << c.time.force_number;
  e << YAML::Key << "dt_max" << YAML::Value << c.time.dt_max;
  e << YAML::Key << "dt_min" << YAML::Value << c.time.dt_min;
  e << YAML::EndMap;
  e << YAML::Key << "free_surface" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "threshold" << YAML::Value << c.free_surface.threshold;
  e << YAML::Key << "scan" << YAML::Value << c.free_surface.scan;
  e << YAML::EndMap;
  e << YAML::Key << "pressure_solver" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "rtol" << YAML::Value << c.pressure_solver.rtol;
  e << YAML::Key << "atol" << YAML::Value << c.pressure_solver.atol;
  e << YAML::Key << "max_iterations" << YAML::Value << c.pressure_solver.max_iterations;
  e << YAML::Key << "reuse_preconditioner" << YAML::Value << c.pressure_solver.reuse_preconditioner;
  e << YAML::EndMap;
  e << YAML::Key << "wcsph" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "equation_of_state" << YAML::Value << c.wcsph.equation_of_state;
  e << YAML::Key << "sound_speed" << YAML::Value << c.wcsph.sound_speed;
  e << YAML::Key << "expected_max_speed" << YAML::Value << c.wcsph.expected_max_speed;
  e << YAML::Key << "artificial_viscosity" << YAML::Value << c.wcsph.artificial_viscosity;
  e << YAML::Key << "laminar_viscosity" << YAML::Value << c.wcsph.laminar_viscosity;
  e << YAML::Key << "density_diffusion" << YAML::Value << c.wcsph.density_diffusion;
  e << YAML::Key << "density_diffusion_coefficient" << YAML::Value << c.wcsph.density_diffusion_coefficient;
  e << YAML::Key << "acoustic_cfl" << YAML::Value << c.wcsph.acoustic_cfl;
  e << YAML::EndMap;
  e << YAML::Key << "collision" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << c.collision.enabled;
  e << YAML::Key << "distance" << YAML::Value << c.collision.distance;
  e << YAML::Key << "restitution" << YAML::Value << c.collision.restitution;
  e << YAML::EndMap;
  e << YAML::Key << "shifting" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "enabled" << YAML::Value << c.shifting.enabled;
  e << YAML::Key << "coefficient" << YAML::Value << c.shifting.coefficient;
  e << YAML::Key << "max_shift" << YAML::Value << c.shifting.max_shift;
  e << YAML::Key << "tensile_correction" << YAML::Value << c.shifting.tensile_correction;
  e << YAML::EndMap;
  e << YAML::Key << "neighbours" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "reorder_interval" << YAML::Value << c.neighbours.reorder_interval;
  e << YAML::EndMap;
  e << YAML::Key << "domain" << YAML::Value << YAML::BeginMap;
  if (c.domain.given) {
    e << YAML::Key << "min" << YAML::Value;
    emit_vector(e, c.domain.min);
    e << YAML::Key << "max" << YAML::Value;
    emit_vector(e, c.domain.max);
  }
  e << YAML::Key << "outside" << YAML::Value << c.domain.outside;
  e << YAML::EndMap;
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "frames" << YAML::Value << c.output.frames;
  e << YAML::Key << "probe_interval" << YAML::Value << c.output.probe_interval;
  e << YAML::EndMap;
  e << YAML::Key << "geometry" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : c.geometry) {
    e << YAML::BeginMap;
    e << YAML::Key << "type" << YAML::Value << block_type_name(g.type);
    if (g.type == GeometryBlock::Type::wall_polyline) {
      e << YAML::Key << "points" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& xy : g.points) emit_vector(e, xy);
      e << YAML::EndSeq;
      e << YAML::Key << "side" << YAML::Value << g.side;
      e << YAML::Key << "layers" << YAML::Value << g.layers;
    } else {
      e << YAML::Key << "min" << YAML::Value;
      emit_vector(e, g.min);
      e << YAML::Key << "max" << YAML::Value;
      emit_vector(e, g.max);
    }
    if (g.type == GeometryBlock::Type::fluid_box) {
      e << YAML::Key << "velocity" << YAML::Value;
      emit_vector(e, g.velocity);
      if (g.has_surface_wave) {
        e << YAML::Key << "surface_wave" << YAML::Value << YAML::Flow << YAML::BeginMap;
        e << YAML::Key << "amplitude" << YAML::Value << g.wave_amplitude;
        e << YAML::Key << "wavelength" << YAML::Value << g.wave_length;
        e << YAML::Key << "phase" << YAML::Value << g.wave_phase;
        e << YAML::EndMap;
      }
    } else {
      e << YAML::Key << "group" << YAML::Value << g.group;
      e << YAML::Key << "velocity" << YAML::Value;
      emit_vector(e, g.wall_velocity);
      const MotionSpec& m = g.motion;
      if (m.type != "none" && m.type != "constant") {
        e << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
        e << YAML::Key << "type" << YAML::Value << m.type;
        if (m.type == "sinusoidal") {
          e << YAML::Key << "amplitude" << YAML::Value;
          emit_vector(e, m.amplitude);
          e << YAML::Key << "angle_amplitude" << YAML::Value << m.angle_amplitude;
          e << YAML::Key << "centre" << YAML::Value;
          emit_vector(e, m.centre);
          e << YAML::Key << "period" << YAML::Value << m.period;
          e << YAML::Key << "phase" << YAML::Value << m.phase;
        } else if (m.type == "piston") {
          e << YAML::Key << "wave_height" << YAML::Value << m.wave_height;
          e << YAML::Key << "period" << YAML::Value << m.period;
          e << YAML::Key << "depth" << YAML::Value << m.depth;
        } else if (m.type == "solitary") {
          e << YAML::Key << "wave_height" << YAML::Value << m.wave_height;
          e << YAML::Key << "depth" << YAML::Value << m.depth;
        } else {
          e << YAML::Key << "file" << YAML::Value << m.file;
          e << YAML::Key << "centre" << YAML::Value;
          emit_vector(e, m.centre);
        }
        if (m.type == "sinusoidal" || m.type == "piston") {
          e << YAML::Key << "ramp" << YAML::Value << m.ramp;
          e << YAML::Key << "stop" << YAML::Value << m.stop;
        }
        e << YAML::EndMap;
      }
    }
    if (g.type == GeometryBlock::Type::tank) {
      e << YAML::Key << "layers" << YAML::Value << g.layers;
      e << YAML::Key << "open_top" << YAML::Value << g.open_top;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  if (!c.probes.empty()) {
    e << YAML::Key << "probes" << YAML::Value << YAML::BeginSeq;
    for (const auto& p : c.probes) {
      e << YAML::Flow << YAML::BeginMap;
      e << YAML::Key << "name" << YAML::Value << p.name;
      e << YAML::Key << "position" << YAML::Value;
      emit_vector(e, p.position);
      if (!p.group.empty()) e << YAML::Key << "group" << YAML::Value << p.group;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  if (!c.gauges.empty()) {
    e << YAML::Key << "gauges" << YAML::Value << YAML::BeginSeq;
    for (const auto& g : c.gauges) {
      e << YAML::Flow << YAML::BeginMap;
      e << YAML::Key << "name" << YAML::Value << g.name;
      e << YAML::Key << "x" << YAML::Value << g.x;
      if (c.dimension == 3) e << YAML::Key << "y" << YAML::Value << g.y;
      if (!g.group.empty()) e << YAML::Key << "group" << YAML::Value << g.group;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace isph
