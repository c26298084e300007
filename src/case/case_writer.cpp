// The resolved configuration, every key with its value or default, as YAML. This is what `isph run` prints at
// start and saves as out/<name>/config.yaml; feeding it back to `isph run` reproduces the run.
#include <yaml-cpp/yaml.h>

#include "case/case.hpp"
#include "case/case_keys.hpp"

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
  // A section mapping holding its declared keys (case_keys.hpp).
  const auto section = [&](const char* name) {
    e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    write_declared_keys(name, c, e);
    e << YAML::EndMap;
  };
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << c.name;
  e << YAML::Key << "dimension" << YAML::Value << c.dimension;
  e << YAML::Key << "scheme" << YAML::Value << c.scheme;
  e << YAML::Key << "particle_spacing" << YAML::Value << c.particle_spacing;
  section("kernel");
  section("fluid");
  e << YAML::Key << "gravity" << YAML::Value;
  emit_vector(e, c.gravity);
  e << YAML::Key << "body_force" << YAML::Value;
  emit_vector(e, c.body_force);
  e << YAML::Key << "periodic" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int flag : c.periodic) e << (flag != 0);
  e << YAML::EndSeq;
  section("time");
  section("free_surface");
  section("pressure_solver");
  section("wcsph");
  section("riemann");
  section("collision");
  section("shifting");
  section("neighbours");
  e << YAML::Key << "domain" << YAML::Value << YAML::BeginMap;
  if (c.domain.given) {
    e << YAML::Key << "min" << YAML::Value;
    emit_vector(e, c.domain.min);
    e << YAML::Key << "max" << YAML::Value;
    emit_vector(e, c.domain.max);
  }
  write_declared_keys("domain", c, e);
  e << YAML::EndMap;
  section("output");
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
        e << YAML::Key << "progressive" << YAML::Value << g.wave_progressive;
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
      e << YAML::Key << "mode" << YAML::Value << g.mode;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace isph
