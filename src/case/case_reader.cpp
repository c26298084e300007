// Reading a case file into a Case: the schema of docs/case-files.md, with its defaults and value checks.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "case/case.hpp"
#include "case/case_keys.hpp"
#include "case/yaml_guard.hpp"
#include "case/yaml_reader.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace isph {

namespace {

std::string format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void require_positive(YamlMapReader& r, const std::string& key, double v) {
  if (!(v > 0.0)) r.fail(key, "value " + format(v) + " must be positive");
}

/// A name from the plain character set (core/text.hpp): names become CSV column headers and directory names, where
/// a comma, a quote, a newline or a control character would break the file or the path.
std::string read_plain_name(YamlMapReader& r, const std::string& key, bool required, const std::string& fallback) {
  const std::string name = required ? r.require_string(key) : r.get_string(key, fallback);
  if (!is_plain_name(name)) r.fail(key, "'" + shown(name) + "' is not a plain name (" + plain_name_rule() + ")");
  return name;
}

/// A probe's or gauge's name: a column of probes.csv or gauges.csv after the column `time`.
std::string read_column_name(YamlMapReader& r) {
  const std::string name = read_plain_name(r, "name", true, "");
  if (name == "time") r.fail("name", "'time' is the name of the first CSV column; choose another");
  return name;
}

// Prescribed motion of a wall block (src/motion/prescribed_motion.hpp); a non-zero `velocity` without `motion` is
// the constant motion.
void read_motion(YamlMapReader& block, const Case& c, GeometryBlock& g) {
  MotionSpec& m = g.motion;
  const int dim = c.dimension;
  const std::vector<double> zero(dim, 0.0);
  m.gravity = 0.0;
  for (double x : c.gravity) m.gravity += x * x;
  m.gravity = std::sqrt(m.gravity);
  if (!block.has("motion")) {
    block.map("motion").finish();
    bool moving = false;
    for (double v : g.wall_velocity) moving |= v != 0.0;
    if (moving) {
      m.type = "constant";
      m.velocity = g.wall_velocity;
    }
    return;
  }
  for (double v : g.wall_velocity)
    if (v != 0.0) block.fail("velocity", "give either 'velocity' (constant motion) or 'motion', not both");
  auto r = block.map("motion");
  m.line = r.line();
  m.type = r.get_choice("type", "", {"sinusoidal", "piston", "solitary", "time_series"});
  if (m.type == "sinusoidal") {
    m.amplitude = r.get_vector("amplitude", dim, zero);
    m.angle_amplitude = r.get_double("angle_amplitude", 0.0);
    if (m.angle_amplitude != 0.0 && dim != 2) r.fail("angle_amplitude", "rotation is available in 2D only");
    m.centre = r.get_vector("centre", dim, zero);
    m.period = r.require_double("period");
    require_positive(r, "period", m.period);
    m.phase = r.get_double("phase", 0.0);
  } else if (m.type == "piston") {
    m.wave_height = r.require_double("wave_height");
    require_positive(r, "wave_height", m.wave_height);
    m.period = r.require_double("period");
    require_positive(r, "period", m.period);
    m.depth = r.require_double("depth");
    require_positive(r, "depth", m.depth);
  } else if (m.type == "solitary") {
    m.wave_height = r.require_double("wave_height");
    require_positive(r, "wave_height", m.wave_height);
    m.depth = r.require_double("depth");
    require_positive(r, "depth", m.depth);
    if (m.wave_height > 0.78 * m.depth)
      r.fail("wave_height", "exceeds the breaking limit 0.78 depth of a solitary wave");
  } else {
    m.file = r.require_string("file");
    // A relative path is relative to the case file.
    if (!m.file.empty() && m.file[0] != '/') {
      const auto slash = c.source.find_last_of('/');
      if (slash != std::string::npos) m.file = c.source.substr(0, slash + 1) + m.file;
    }
    m.centre = r.get_vector("centre", dim, zero);
  }
  if (m.type == "sinusoidal" || m.type == "piston") {
    m.ramp = r.get_double("ramp", m.type == "piston" ? 2.0 * m.period : 0.0);
    if (m.ramp < 0.0) r.fail("ramp", "must not be negative");
    m.stop = r.get_double("stop", -1.0);
  }
  if (!(m.gravity > 0.0) && (m.type == "piston" || m.type == "solitary")) r.fail("type", "a wavemaker needs gravity");
  r.finish();
}

void read_geometry(YamlMapReader& root, Case& c) {
  int index = 0;
  for (auto& block : root.list_of_maps("geometry")) {
    GeometryBlock g;
    g.line = block.line();
    const std::string type = block.get_choice("type", "", {"fluid_box", "wall_box", "tank", "wall_polyline"});
    g.type = type == "fluid_box"  ? GeometryBlock::Type::fluid_box
             : type == "wall_box" ? GeometryBlock::Type::wall_box
             : type == "tank"     ? GeometryBlock::Type::tank
                                  : GeometryBlock::Type::wall_polyline;
    if (g.type == GeometryBlock::Type::wall_polyline) {
      if (c.dimension != 2) block.fail("type", "wall_polyline is available in 2D only");
      const YAML::Node node = block.raw("points");
      if (!node.IsSequence() || node.size() < 2) block.fail("points", "expected a list of at least two [x, y] points");
      for (const auto& item : node) {
        if (!item.IsSequence() || item.size() != 2) block.fail("points", "every point must be a list [x, y]");
        std::vector<double> xy;
        for (const auto& v : item) xy.push_back(block.number("points", v));
        if (!g.points.empty() && xy == g.points.back()) block.fail("points", "two consecutive points coincide");
        g.points.push_back(xy);
      }
      g.side = block.get_choice("side", "right", {"right", "left"});
      g.min = g.max = g.points.front();
      for (const auto& xy : g.points)
        for (int d = 0; d < 2; ++d) {
          g.min[d] = std::min(g.min[d], xy[d]);
          g.max[d] = std::max(g.max[d], xy[d]);
        }
      g.layers = static_cast<int>(block.get_int("layers", 0, 0, 20));
    } else {
      g.min = block.require_vector("min", c.dimension);
      g.max = block.require_vector("max", c.dimension);
      for (int d = 0; d < c.dimension; ++d)
        if (!(g.max[d] > g.min[d])) block.fail("max", "must exceed 'min' in every component");
    }
    if (g.type == GeometryBlock::Type::fluid_box) {
      g.velocity = block.get_vector("velocity", c.dimension, std::vector<double>(c.dimension, 0.0));
      if (block.has("surface_wave")) {
        auto w = block.map("surface_wave");
        g.has_surface_wave = true;
        g.wave_amplitude = w.require_double("amplitude");
        g.wave_length = w.require_double("wavelength");
        require_positive(w, "wavelength", g.wave_length);
        g.wave_phase = w.get_double("phase", 0.0);
        g.wave_progressive = w.get_bool("progressive", false);
        if (g.wave_progressive && g.velocity != std::vector<double>(c.dimension, 0.0))
          w.fail("progressive", "sets the particles' velocity: give no 'velocity' with it");
        if (std::abs(g.wave_amplitude) >= g.max[c.dimension - 1] - g.min[c.dimension - 1])
          w.fail("amplitude", "must be smaller than the box's depth");
        w.finish();
      } else {
        block.map("surface_wave").finish();
      }
    } else {
      g.group = read_plain_name(block, "group", false, type + std::to_string(index));
      g.wall_velocity = block.get_vector("velocity", c.dimension, std::vector<double>(c.dimension, 0.0));
      read_motion(block, c, g);
    }
    if (g.type == GeometryBlock::Type::tank) {
      g.layers = static_cast<int>(block.get_int("layers", 0, 0, 20));
      g.open_top = block.get_bool("open_top", false);
    }
    block.finish();
    c.geometry.push_back(g);
    ++index;
  }
  if (c.geometry.empty()) root.fail("geometry", "is required: a list of fluid_box, wall_box and tank blocks");
  bool any_fluid = false;
  for (const auto& g : c.geometry) any_fluid |= g.type == GeometryBlock::Type::fluid_box;
  if (!any_fluid) root.fail("geometry", "has no fluid_box block: there would be no fluid");
}

void read_gauges(YamlMapReader& root, Case& c) {
  std::set<std::string> names;  // a set: checking every pair would cost O(n^2) for n gauges
  for (auto& g : root.list_of_maps("gauges")) {
    Gauge gauge;
    gauge.line = g.line();
    gauge.name = read_column_name(g);
    if (!names.insert(gauge.name).second) g.fail("name", "'" + gauge.name + "' is used by two gauges");
    gauge.x = g.require_double("x");
    if (c.dimension == 3) gauge.y = g.require_double("y");
    gauge.group = g.get_string("group", "");
    gauge.mode = g.get_choice("mode", "top", {"top", "column"});
    g.finish();
    c.gauges.push_back(gauge);
  }
}

void read_probes(YamlMapReader& root, Case& c) {
  std::set<std::string> names;  // a set: checking every pair would cost O(n^2) for n probes
  for (auto& p : root.list_of_maps("probes")) {
    Probe probe;
    probe.line = p.line();
    probe.name = read_column_name(p);
    if (!names.insert(probe.name).second) p.fail("name", "'" + probe.name + "' is used by two probes");
    probe.position = p.require_vector("position", c.dimension);
    probe.group = p.get_string("group", "");
    p.finish();
    c.probes.push_back(probe);
  }
}

Case read_root(YAML::Node root_node, std::shared_ptr<YamlSource> source) {
  if (!root_node.IsDefined() || root_node.IsNull())
    throw InputError(source->file +
                     ": the case file is empty (expected a YAML mapping with at least name, "
                     "particle_spacing, time and geometry)");
  if (!root_node.IsMap())
    throw InputError(source->file + ":" + std::to_string(root_node.Mark().line + 1) +
                     ": the case file must be a YAML mapping of keys to values");
  YamlMapReader root(root_node, "", source);
  Case c;
  c.source = source->file;
  // The name is the default output directory, out/<name>.
  c.name = read_plain_name(root, "name", true, "");
  c.dimension = static_cast<int>(root.get_int("dimension", c.dimension, 2, 3));
  const int dim = c.dimension;
  c.scheme = root.get_choice("scheme", c.scheme, {"isph", "wcsph", "riemann"});
  c.particle_spacing = root.require_double("particle_spacing");
  c.particle_spacing_at = root.where("particle_spacing");
  require_positive(root, "particle_spacing", c.particle_spacing);

  std::vector<double> g(dim, 0.0);
  g[dim - 1] = -9.81;
  c.gravity = root.get_vector("gravity", dim, g);
  c.body_force = root.get_vector("body_force", dim, std::vector<double>(dim, 0.0));
  c.periodic = root.get_bool_vector("periodic", dim, std::vector<int>(dim, 0));
  // The sections' scalar keys, from their one declaration each (case_keys.cpp).
  std::map<std::string, YamlMapReader> sections;
  read_declared_keys(root, c, sections);
  {
    YamlMapReader& dm = sections.at("domain");
    c.domain.given = dm.has("min") || dm.has("max");
    if (c.domain.given) {
      c.domain.at = dm.where("min");
      c.domain.min = dm.require_vector("min", dim);
      c.domain.max = dm.require_vector("max", dim);
      for (int d = 0; d < dim; ++d)
        if (!(c.domain.max[d] > c.domain.min[d])) dm.fail("max", "must exceed 'min' in every component");
    }
    for (int d = 0; d < dim; ++d)
      if (c.periodic[d] && !c.domain.given)
        root.fail("periodic", "axis " + std::to_string(d) +
                                  " is periodic, which needs 'domain' (min and max) to "
                                  "give the period");
  }
  for (const auto& [name, section] : sections) section.finish();
  read_geometry(root, c);
  read_probes(root, c);
  read_gauges(root, c);
  root.finish();
  return c;
}

}  // namespace

Case read_case_text(const std::string& text, const std::string& source, const std::vector<Override>& overrides) {
  auto src = std::make_shared<YamlSource>();
  src->file = source;
  YAML::Node root = load_guarded_yaml(text, source, "the case file");
  if (!overrides.empty() && (!root.IsDefined() || root.IsNull())) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& o : overrides) {
    if (root.IsMap()) apply_override(root, o.path, o.value);
    src->overridden.insert(o.path);
  }
  try {
    return read_root(root, src);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Case read_case(const std::string& path, const std::vector<Override>& overrides) {
  return read_case_text(read_limited_file(path, case_file_limit, "case file"), path, overrides);
}

}  // namespace isph
