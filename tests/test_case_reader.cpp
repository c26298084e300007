// Case files (src/case/case.hpp): parsing with defaults, every kind of input error with the message naming
// file:line, key and value (docs/usage.md: a bad case file is an InputError, exit status 2), --set overrides, and
// the geometry checks of build_scene (src/geometry/scene.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "geometry/scene.hpp"

namespace {

using Catch::Matchers::Contains;
using isph::Override;

// A valid case; line numbers matter for the messages checked below.
const std::vector<std::string> base_lines = {
    "name: t",                                                         // line 1
    "dimension: 2",                                                    // line 2
    "particle_spacing: 0.01",                                          // line 3
    "time: {end: 1.0}",                                                // line 4
    "geometry:",                                                       // line 5
    "  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: true}",  // line 6
    "  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}",             // line 7
};

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

const std::string base_text = join(base_lines);

/// The base case with line `line` (1-based) replaced by `replacement` (which may hold several lines).
std::string with_line(int line, const std::string& replacement) {
  auto lines = base_lines;
  lines.at(line - 1) = replacement;
  return join(lines);
}

/// The base case with `extra` inserted before line `line`.
std::string with_inserted(int line, const std::string& extra) {
  auto lines = base_lines;
  lines.insert(lines.begin() + (line - 1), extra);
  return join(lines);
}

/// The message of the InputError that reading `text` throws; "" if it reads fine. Any other exception type
/// escapes and fails the test: every bad input must be an InputError.
std::string read_error(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    isph::read_case_text(text, "test.yaml", overrides);
  } catch (const isph::InputError& e) {
    return e.what();
  }
  return "";
}

/// The message of the InputError that build_scene throws for a case that reads fine; "" if it builds.
template <int Dim>
std::string scene_error(const std::string& text) {
  const isph::Case c = isph::read_case_text(text, "test.yaml");
  try {
    isph::build_scene<Dim>(c);
  } catch (const isph::InputError& e) {
    return e.what();
  }
  return "";
}

/// The message of the InputError that reading the case file at `path` throws; "" if it reads fine.
std::string read_case_error(const std::string& path) {
  try {
    isph::read_case(path);
  } catch (const isph::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a valid case reads with its values and the documented defaults", "[case]") {
  const isph::Case c = isph::read_case_text(base_text, "test.yaml");
  CHECK(c.source == "test.yaml");
  CHECK(c.name == "t");
  CHECK(c.dimension == 2);
  CHECK(c.scheme == "isph");
  CHECK(c.particle_spacing == 0.01);
  CHECK(c.kernel.type == "wendland_c2");
  CHECK(c.kernel.h_over_dx == 1.3);
  CHECK(c.h() == Approx(0.013).epsilon(1e-15));
  CHECK(c.fluid.density == 1000.0);
  CHECK(c.gravity == std::vector<double>{0.0, -9.81});
  CHECK(c.periodic == std::vector<int>{0, 0});
  CHECK(c.time.end == 1.0);
  CHECK(c.time.output_interval == Approx(1.0 / 50.0));
  CHECK(c.free_surface.threshold == 1.5);
  CHECK(c.free_surface.scan);
  CHECK_FALSE(c.domain.given);
  REQUIRE(c.geometry.size() == 2);
  CHECK(c.geometry[0].type == isph::GeometryBlock::Type::tank);
  CHECK(c.geometry[0].open_top);
  CHECK(c.geometry[0].layers == 0);
  CHECK(c.geometry[0].max == std::vector<double>{0.3, 0.3});
  CHECK(c.geometry[0].line == 6);
  CHECK(c.geometry[1].type == isph::GeometryBlock::Type::fluid_box);
  CHECK(c.geometry[1].max == std::vector<double>{0.3, 0.2});
  CHECK(c.geometry[1].line == 7);

  // In 3D gravity points along -z and the surface threshold is 2.4.
  const isph::Case c3 = isph::read_case_text(R"(
name: t3
dimension: 3
particle_spacing: 0.02
time: {end: 1.0}
geometry:
  - {type: fluid_box, min: [0, 0, 0], max: [0.2, 0.2, 0.2]}
)",
                                             "test3.yaml");
  CHECK(c3.gravity == std::vector<double>{0.0, 0.0, -9.81});
  CHECK(c3.free_surface.threshold == 2.4);
}

TEST_CASE("an unknown key is an InputError naming the key and its file:line", "[case]") {
  const std::string top = read_error(with_inserted(4, "bogus_key: 3"));
  CHECK_THAT(top, Contains("test.yaml:4") && Contains("unknown key") && Contains("bogus_key"));
  // Inside a nested mapping the full path is named.
  const std::string nested = read_error(with_inserted(4, "kernel: {type: wendland_c2, smoothing: 2}"));
  CHECK_THAT(nested, Contains("test.yaml:4") && Contains("kernel.smoothing"));
  // Inside a list item: the item's index is part of the path.
  const std::string in_block =
      read_error(with_line(7, "  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2], colour: blue}"));
  CHECK_THAT(in_block, Contains("test.yaml:7") && Contains("geometry.1.colour"));
  // A misspelt key in a block mapping on its own line.
  const std::string block = read_error(with_line(4, "time:\n  end: 1.0\n  ouput_interval: 0.1"));
  CHECK_THAT(block, Contains("test.yaml:6") && Contains("time.ouput_interval"));
}

TEST_CASE("a value of the wrong type is an InputError naming the key and the value", "[case]") {
  const std::string word = read_error(with_line(3, "particle_spacing: abc"));
  CHECK_THAT(word,
             Contains("test.yaml:3") && Contains("particle_spacing") && Contains("'abc'") && Contains("not a number"));
  const std::string list = read_error(with_line(3, "particle_spacing: [1, 2]"));
  CHECK_THAT(list, Contains("particle_spacing") && Contains("a list"));
  // Decimal numbers only: no hexadecimal, no inf/nan.
  CHECK_THAT(read_error(with_line(3, "particle_spacing: 0x10")), Contains("'0x10'"));
  CHECK_THAT(read_error(with_line(3, "particle_spacing: .nan")), Contains("particle_spacing"));
  CHECK_THAT(read_error(with_line(4, "time: {end: inf}")), Contains("time.end") && Contains("'inf'"));
  // An integer key given a fraction, a boolean given a word, a vector of the wrong length.
  CHECK_THAT(read_error(with_line(2, "dimension: 2.5")), Contains("dimension") && Contains("'2.5'"));
  CHECK_THAT(read_error(with_line(6, "  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: maybe}")),
             Contains("test.yaml:6") && Contains("geometry.0.open_top") && Contains("'maybe'"));
  CHECK_THAT(read_error(with_line(7, "  - {type: fluid_box, min: [0], max: [0.3, 0.2]}")),
             Contains("geometry.1.min") && Contains("expected a list of 2 numbers"));
  // A choice outside its list.
  CHECK_THAT(read_error(with_inserted(4, "kernel: {type: gaussian}")),
             Contains("kernel.type") && Contains("'gaussian'") && Contains("wendland_c2"));
  CHECK_THAT(read_error(with_line(6, "  - {type: pool, min: [0, 0], max: [0.3, 0.3]}")),
             Contains("geometry.0.type") && Contains("'pool'"));
  // A mapping where a number is expected.
  CHECK_THAT(read_error(with_line(4, "time: 1.0")), Contains("time") && Contains("expected a mapping"));
}

TEST_CASE("a negative or zero particle spacing is an InputError", "[case]") {
  const std::string negative = read_error(with_line(3, "particle_spacing: -0.01"));
  CHECK_THAT(negative,
             Contains("test.yaml:3") && Contains("particle_spacing") && Contains("-0.01") && Contains("positive"));
  CHECK_THAT(read_error(with_line(3, "particle_spacing: 0")), Contains("particle_spacing") && Contains("positive"));
  // Other range checks work the same way.
  CHECK_THAT(read_error(with_inserted(4, "kernel: {h_over_dx: 5}")), Contains("kernel.h_over_dx") && Contains("5"));
  CHECK_THAT(read_error(with_line(4, "time: {end: -1}")), Contains("time.end") && Contains("positive"));
  CHECK_THAT(read_error(with_line(7, "  - {type: fluid_box, min: [0, 0.3], max: [0.3, 0.2]}")),
             Contains("geometry.1.max") && Contains("must exceed"));
}

TEST_CASE("a missing required key is an InputError naming it", "[case]") {
  auto without = [](int line) {
    auto lines = base_lines;
    lines.erase(lines.begin() + (line - 1));
    return join(lines);
  };
  CHECK_THAT(read_error(without(1)), Contains("'name'") && Contains("required"));
  CHECK_THAT(read_error(without(3)), Contains("'particle_spacing'") && Contains("required"));
  CHECK_THAT(read_error(without(4)), Contains("'time.end'") && Contains("required"));
  CHECK_THAT(read_error(with_line(7, "  - {type: fluid_box, min: [0, 0]}")),
             Contains("test.yaml:7") && Contains("geometry.1.max") && Contains("required"));
  // geometry: absent, or without any fluid.
  auto lines = base_lines;
  lines.resize(4);
  CHECK_THAT(read_error(join(lines)), Contains("'geometry'") && Contains("required"));
  CHECK_THAT(read_error(with_line(7, "")), Contains("no fluid_box"));
  // Periodic axes need the domain that gives the period.
  CHECK_THAT(read_error(with_inserted(4, "periodic: [true, false]")), Contains("periodic") && Contains("domain"));
}

TEST_CASE("empty, non-mapping and malformed case files are InputErrors", "[case]") {
  CHECK_THAT(read_error(""), Contains("test.yaml") && Contains("empty"));
  CHECK_THAT(read_error("# only a comment\n\n"), Contains("empty"));
  CHECK_THAT(read_error("- a\n- b\n"), Contains("test.yaml:1") && Contains("mapping"));
  CHECK_THAT(read_error(with_line(4, "time: {end: 1.0")), Contains("test.yaml:") && Contains("malformed YAML"));
  CHECK_THAT(read_error(std::string("name: t\0x", 9)), Contains("NUL"));
  // A key given twice.
  CHECK_THAT(read_error(with_inserted(4, "particle_spacing: 0.02")), Contains("given twice"));
}

TEST_CASE("--set overrides change values, including nested keys and list items", "[case]") {
  const isph::Case c = isph::read_case_text(base_text, "test.yaml",
                                            {{"particle_spacing", "0.02"},
                                             {"time.end", "2.5"},          // inside an existing flow mapping
                                             {"kernel.h_over_dx", "1.5"},  // a mapping absent from the file
                                             {"kernel.type", "quintic_spline"},
                                             {"geometry.1.max", "[0.25, 0.15]"},  // a list item
                                             {"geometry.0.open_top", "false"},
                                             {"gravity", "[0, -1]"}});
  CHECK(c.particle_spacing == 0.02);
  CHECK(c.time.end == 2.5);
  CHECK(c.kernel.h_over_dx == 1.5);
  CHECK(c.kernel.type == "quintic_spline");
  CHECK(c.geometry[1].max == std::vector<double>{0.25, 0.15});
  CHECK(c.geometry[1].min == std::vector<double>{0.0, 0.0});  // the rest of the item is untouched
  CHECK_FALSE(c.geometry[0].open_top);
  CHECK(c.gravity == std::vector<double>{0.0, -1.0});
  // Later overrides win over earlier ones.
  const isph::Case twice =
      isph::read_case_text(base_text, "test.yaml", {{"particle_spacing", "0.02"}, {"particle_spacing", "0.005"}});
  CHECK(twice.particle_spacing == 0.005);
  // A case given entirely on the command line.
  const isph::Case from_nothing = isph::read_case_text("", "none.yaml",
                                                       {{"name", "cli"},
                                                        {"particle_spacing", "0.05"},
                                                        {"time.end", "1"},
                                                        {"geometry", "[{type: fluid_box, min: [0, 0], max: [1, 1]}]"}});
  CHECK(from_nothing.name == "cli");
  CHECK(from_nothing.geometry.size() == 1);
}

TEST_CASE("a bad --set override is an InputError naming the override", "[case]") {
  // Unknown keys, at the top and nested: reported as coming from --set, not from a line of the file.
  CHECK_THAT(read_error(base_text, {{"bogus", "1"}}), Contains("--set bogus") && Contains("unknown key"));
  CHECK_THAT(read_error(base_text, {{"time.ends", "1"}}), Contains("--set time.ends") && Contains("time.ends"));
  CHECK_THAT(read_error(base_text, {{"geometry.1.colour", "red"}}), Contains("geometry.1.colour"));
  // A bad value: the message names the override.
  CHECK_THAT(read_error(base_text, {{"particle_spacing", "-1"}}),
             Contains("--set particle_spacing") && Contains("positive"));
  CHECK_THAT(read_error(base_text, {{"particle_spacing", "fast"}}), Contains("'fast'"));
  // Paths that do not fit the document.
  CHECK_THAT(read_error(base_text, {{"geometry.5.max", "[1, 1]"}}), Contains("past the end"));
  CHECK_THAT(read_error(base_text, {{"name.first", "x"}}), Contains("--set name.first"));
  CHECK_THAT(read_error(base_text, {{"time..end", "1"}}), Contains("empty component"));
  CHECK_THAT(read_error(base_text, {{"", "1"}}), Contains("--set"));
  CHECK_THAT(read_error(base_text, {{"gravity", "[0, -1"}}), Contains("not valid YAML"));
}

TEST_CASE("the resolved configuration reads back to the same case", "[case]") {
  // case_to_yaml is saved as config.yaml and documented to reproduce the run: reading it back must give the same
  // resolved case, so writing that again gives the same text.
  const isph::Case c = isph::read_case_text(with_inserted(4,
                                                          "scheme: wcsph\nwcsph: {sound_speed: 30}\nprobes: "
                                                          "[{name: bottom, position: [0.15, 0.0]}]"),
                                            "test.yaml");
  const std::string yaml = case_to_yaml(c);
  const isph::Case back = isph::read_case_text(yaml, "config.yaml");
  CHECK(case_to_yaml(back) == yaml);
  CHECK(back.scheme == "wcsph");
  CHECK(back.wcsph.sound_speed == 30.0);
  CHECK(back.particle_spacing == c.particle_spacing);
  CHECK(back.free_surface.threshold == c.free_surface.threshold);
  REQUIRE(back.probes.size() == 1);
  CHECK(back.probes[0].position == std::vector<double>{0.15, 0.0});
  REQUIRE(back.geometry.size() == 2);
  CHECK(back.geometry[0].open_top);
}

TEST_CASE("geometry errors of build_scene are InputErrors naming the block", "[case][scene]") {
  // The base case builds.
  CHECK(scene_error<2>(base_text).empty());

  // Fluid overlapping a wall box (no tank).
  const std::string in_wall =
      scene_error<2>(join({"name: t", "dimension: 2", "particle_spacing: 0.01", "time: {end: 1.0}",
                           "geometry:", "  - {type: wall_box, min: [0.1, 0], max: [0.2, 0.1]}",
                           "  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}"}));
  CHECK_THAT(in_wall,
             Contains("test.yaml:7") && Contains("fluid_box overlaps the wall_box") && Contains("test.yaml:6"));

  // Fluid reaching outside every tank.
  const std::string outside = scene_error<2>(with_line(7, "  - {type: fluid_box, min: [0, 0], max: [0.4, 0.2]}"));
  CHECK_THAT(outside, Contains("test.yaml:7") && Contains("outside every tank"));

  // Two fluid boxes overlapping.
  const std::string two_fluids =
      scene_error<2>(base_text + "  - {type: fluid_box, min: [0.1, 0.1], max: [0.2, 0.2]}\n");
  CHECK_THAT(two_fluids, Contains("overlaps the fluid_box"));

  // A probe outside the (automatic) domain.
  const std::string probe = scene_error<2>(base_text + "probes:\n  - {name: far, position: [5, 5]}\n");
  CHECK_THAT(probe, Contains("test.yaml") && Contains("probe 'far'") && Contains("outside the domain"));
  // ... and inside it, no error.
  CHECK(scene_error<2>(base_text + "probes:\n  - {name: near, position: [0.15, 0.05]}\n").empty());

  // A block reaching outside a given domain box.
  const std::string domain = scene_error<2>(with_inserted(4, "domain: {min: [0, 0], max: [0.2, 0.5]}"));
  CHECK_THAT(domain, Contains("outside the domain box"));

  // A fluid box thinner than one spacing holds no particle.
  const std::string thin = scene_error<2>(with_line(7, "  - {type: fluid_box, min: [0, 0], max: [0.3, 0.005]}"));
  CHECK_THAT(thin, Contains("test.yaml:7") && Contains("holds no particle"));

  // In 3D as well.
  const std::string outside_3d = scene_error<3>(R"(name: t3
dimension: 3
particle_spacing: 0.02
time: {end: 1.0}
geometry:
  - {type: tank, min: [0, 0, 0], max: [0.2, 0.2, 0.3], open_top: true}
  - {type: fluid_box, min: [0, 0, 0], max: [0.2, 0.3, 0.1]}
)");
  CHECK_THAT(outside_3d, Contains("test.yaml:7") && Contains("outside every tank"));
}

TEST_CASE("hostile input: integers are read exactly as 64 bits and refused outside their range", "[case][hostile]") {
  // Each of these ran before, truncated to 32 bits: 4294967298 = 2^32 + 2 ran as dimension 2.
  CHECK_THAT(read_error(with_line(2, "dimension: 4294967298")),
             Contains("test.yaml:2: key 'dimension': value 4294967298 is outside the accepted range [2, 3]"));
  CHECK_THAT(read_error(with_line(6, "  - {type: tank, min: [0, 0], max: [0.3, 0.3], layers: 4294967299}")),
             Contains("key 'geometry.0.layers': value 4294967299 is outside the accepted range [0, 20]"));
  CHECK_THAT(read_error(base_text, {{"pressure_solver.reuse_preconditioner", "4294967301"}}),
             Contains("outside the accepted range [1, 1000]"));
  CHECK_THAT(read_error(base_text, {{"neighbours.reorder_interval", "4294967296"}}),
             Contains("outside the accepted range [0, 2147483647]"));
  CHECK_THAT(read_error(base_text, {{"pressure_solver.max_iterations", "4294967297"}}),
             Contains("outside the accepted range [1, 1000000]"));
  CHECK_THAT(read_error(base_text, {{"dimension", "4294967298"}}), Contains("--set dimension"));
  // Past 64 bits, and not integers at all.
  CHECK_THAT(read_error(base_text, {{"dimension", "99999999999999999999"}}), Contains("outside the accepted range"));
  CHECK_THAT(read_error(base_text, {{"dimension", "2.0"}}), Contains("'2.0' is not an integer"));
  CHECK_THAT(read_error(base_text, {{"dimension", "0x2"}}), Contains("'0x2' is not an integer"));
  // A list index past 64 bits is past the end of the list, with a message (it was std::stoul's exception).
  CHECK_THAT(read_error(base_text, {{"geometry.99999999999999999999.max", "[1, 1]"}}),
             Contains("--set geometry.99999999999999999999.max: index 99999999999999999999 is past the end"));
}

TEST_CASE("hostile input: numbers are decimal, with nothing after them", "[case][hostile]") {
  double v = 0.0;
  for (const char* good : {"1", "-2.5", "+.5", "3.", "1e-3", "2.5E+4", "1e-400"}) CHECK(isph::parse_decimal(good, v));
  for (const char* bad : {"", ".", "0x10", "0x1p-4", "inf", "-inf", "nan", "0.01abc", " 1", "1 ", "1e", "1e+", "--1"})
    CHECK_FALSE(isph::parse_decimal(bad, v));
  bool out_of_range = false;
  CHECK_FALSE(isph::parse_decimal("1e999", v, &out_of_range));
  CHECK(out_of_range);
  std::int64_t i = 0;
  CHECK(isph::parse_int64("-9223372036854775808", i));
  CHECK(i == INT64_MIN);
  CHECK_FALSE(isph::parse_int64("9223372036854775808", i, &out_of_range));
  CHECK(out_of_range);
  CHECK_THAT(read_error(with_line(4, "time: {end: 0x10}")), Contains("value '0x10' is not a number"));
}

TEST_CASE("hostile input: one document, no tags, valid UTF-8, bounded nesting and fixed-length lists",
          "[case][hostile]") {
  CHECK_THAT(read_error(base_text + "---\nname: second\n"), Contains("test.yaml:8: a second YAML document"));
  CHECK_THAT(read_error(with_line(1, "name: !custom t")), Contains("test.yaml:1: tag '!custom'"));
  CHECK_THAT(read_error(with_line(1, "name: !!str t")), Contains("tag 'tag:yaml.org,2002:str'"));
  CHECK_THAT(read_error(with_line(1, "name: t\xff")), Contains("test.yaml:1: byte 7 is not valid UTF-8"));
  CHECK_THAT(read_error(with_line(1, "name: t\xc0\xaf")), Contains("not valid UTF-8"));  // an overlong '/'
  CHECK(read_error(with_line(1, "name: t # caf\xc3\xa9")).empty());                      // UTF-8 in a comment
  CHECK_THAT(read_error(base_text + "extra: " + std::string(600, '[') + std::string(600, ']') + "\n"),
             Contains("test.yaml:8: nesting deeper than 16 levels"));
  // A list the schema fixes to one number per axis is refused at its fourth item, whatever its length.
  CHECK_THAT(read_error(with_inserted(4, "gravity: [0, 0, 0, 0, 0, 0]")),
             Contains("test.yaml:4: key 'gravity': a list of more than 3 items"));
  CHECK_THAT(read_error(base_text, {{"gravity", "[0, 0, 0, 0]"}}), Contains("--set gravity"));
  // ... while the lists of blocks, probes, gauges and points may be long, also from --set.
  CHECK(read_error(base_text, {{"geometry",
                                "[{type: fluid_box, min: [0, 0], max: [1, 1]}, {type: wall_box, "
                                "min: [2, 0], max: [3, 1]}, {type: wall_box, min: [4, 0], max: [5, 1]}, "
                                "{type: wall_box, min: [6, 0], max: [7, 1]}]"}})
            .empty());
  // A quote left open would make the rest of the file one string.
  CHECK_THAT(read_error(with_line(1, "name: \"t")), Contains("test.yaml:1: the quote \" opened here is never closed"));
  CHECK_THAT(read_error(with_line(1, "name: 't")), Contains("the quote ' opened here is never closed"));
  CHECK(read_error(with_line(1, "name: 'it''s'")).find("never closed") == std::string::npos);
}

TEST_CASE("hostile input: names are plain, and every echoed value is short", "[case][hostile]") {
  CHECK_THAT(read_error(with_line(1, "name: \"t\\nx\"")), Contains("key 'name': 't\\nx' is not a plain name"));
  CHECK_THAT(read_error(with_line(1, "name: \"t\\x01\"")), Contains("'t\\x01' is not a plain name"));
  CHECK_THAT(read_error(with_line(1, "name: ..")), Contains("not a plain name"));
  CHECK_THAT(read_error(with_line(1, "name: " + std::string(65, 'a'))), Contains("not a plain name"));
  CHECK(read_error(with_line(1, "name: " + std::string(64, 'a'))).empty());
  CHECK_THAT(read_error(base_text + "probes:\n  - {name: \"p\\n1\", position: [0.1, 0.1]}\n"),
             Contains("key 'probes.0.name': 'p\\n1' is not a plain name"));
  CHECK_THAT(read_error(base_text + "gauges:\n  - {name: \"a,b\", x: 0.1}\n"), Contains("'a,b' is not a plain name"));
  CHECK_THAT(read_error(base_text + "gauges:\n  - {name: g, x: 0.1, mode: lowest}\n"),
             Contains("key 'gauges.0.mode': value 'lowest' is not one of: top, column"));
  CHECK_THAT(read_error(with_line(6, "  - {type: tank, group: \"a b\", min: [0, 0], max: [0.3, 0.3]}")),
             Contains("key 'geometry.0.group': 'a b' is not a plain name"));
  // A million-character value is echoed as 40 characters and its length.
  const std::string message = read_error(with_line(1, "name: " + std::string(1000000, 'a')));
  CHECK_THAT(message, Contains("... (1000000 characters)"));
  CHECK(message.size() < 300);
  CHECK(isph::shown("a\tb\x7f") == "a\\tb\\x7F");
}

TEST_CASE("hostile input: a case file is read up to its size limit only", "[case][hostile]") {
  CHECK_THAT(read_case_error("/dev/zero"), Contains("/dev/zero: the case file is larger than the limit of 1 MiB"));
  CHECK_THAT(read_case_error("/tmp"), Contains("/tmp: is a directory, not a case file"));
  CHECK_THAT(read_case_error("/nonexistent/case.yaml"), Contains("cannot open the case file"));
}

TEST_CASE("hostile input: the memory of the cells is estimated before they are allocated", "[case][hostile][scene]") {
  CHECK_THAT(scene_error<2>(with_inserted(4, "domain: {min: [-1e6, -1e6], max: [1e6, 1e6]}")),
             Contains("test.yaml:4: key 'domain': the domain") && Contains("cells"));
  CHECK_THAT(scene_error<2>(with_inserted(4, "domain: {min: [-1e300, -1e300], max: [1e300, 1e300]}")),
             Contains("more than 1e308 cells"));
  // Blocks far apart make a large default domain.
  CHECK_THAT(scene_error<2>(base_text + "  - {type: wall_box, min: [1e9, 0], max: [1000000000.1, 0.1]}\n"),
             Contains("key 'geometry': the domain"));
  // A wall_box that holds no particle would not be a wall.
  CHECK_THAT(scene_error<2>(base_text + "  - {type: wall_box, min: [1, 0], max: [1.001, 0.1]}\n"),
             Contains("wall_box is thinner than one particle spacing"));
}

TEST_CASE("wall_box normals: a face buried in another wall block is left out", "[case][scene]") {
  // The obstacle of cases/dam_break_3d.yaml at dx = 0.04: a box 0.161 m long and high (4 particles and 1 mm to
  // spare) standing on a tank's floor, so that its bottom row is 0.02 m from the floor and 0.021 m from the front.
  const std::string text =
      "name: t\ndimension: 3\nparticle_spacing: 0.04\ngravity: [0, 0, -9.81]\ntime: {end: 1.0}\ngeometry:\n"
      "  - {type: tank, min: [0, 0, 0], max: [1.2, 0.8, 0.6]}\n"
      "  - {type: wall_box, group: obstacle, min: [0.6635, 0.2985, 0.0], max: [0.8245, 0.7015, 0.161]}\n"
      "  - {type: fluid_box, min: [0.88, 0, 0], max: [1.2, 0.8, 0.4]}\n";
  const isph::Case c = isph::read_case_text(text, "test.yaml");
  const auto scene = isph::build_scene<3>(c);
  const auto& p = scene.particles;
  const int obstacle = 1;  // the groups follow the wall blocks' order
  REQUIRE(scene.groups.at(obstacle).name == "obstacle");
  int n_front = 0, n_front_floor = 0, n_top_edge = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.group[i] != obstacle) continue;
    const auto& x = p.position[i];
    const auto& n = p.wall_normal[i];
    const bool front = std::abs(x[0] - (0.6635 + 3.5 * 0.04)) < 1e-9;
    const bool mid_y = x[1] > 0.2985 + 0.04 && x[1] < 0.7015 - 0.04;
    if (!front || !mid_y) continue;
    ++n_front;
    if (std::abs(x[2] - 0.02) < 1e-9) {
      // The bottom row of the front face: the box's bottom face beneath it, 0.02 m away, is buried in the tank's
      // floor, and the front face is less than dx/2 farther (0.021 m), so the normal is the front face's (it was
      // (0, 0, -1), into the floor, and the wall contact let fluid into the box's front face at the floor).
      ++n_front_floor;
      CHECK(n[0] == Approx(1.0));
      CHECK(n[2] == Approx(0.0).margin(1e-12));
    } else if (std::abs(x[2] - 0.14) < 1e-9) {
      // The top edge: front and top faces equally near (0.021 m), neither buried.
      ++n_top_edge;
      CHECK(n[0] == Approx(std::sqrt(0.5)));
      CHECK(n[2] == Approx(std::sqrt(0.5)));
    } else {
      CHECK(n[0] == Approx(1.0));
    }
  }
  CHECK(n_front == 8 * 4);  // y rows 1..8 of 10, z rows 0..3
  CHECK(n_front_floor == 8);
  CHECK(n_top_edge == 8);
}

TEST_CASE("surface_wave.progressive starts the fluid with the Airy velocities of the wave", "[case][scene]") {
  // Depth d = 0.5, wavelength 2 (k = pi): omega^2 = g k tanh(k d). Every fluid particle carries
  // u = a omega cosh(k z) / sinh(k d) cos(k x), w = a omega sinh(k z) / sinh(k d) sin(k x) (z above the bed): the
  // potential flow of the wave eta = a cos(k x) travelling towards +x (Dean & Dalrymple 1991, ch. 3), exact to
  // round-off.
  const std::string text =
      "name: t\ndimension: 2\nparticle_spacing: 0.02\ntime: {end: 1.0}\nperiodic: [true, false]\n"
      "domain: {min: [0, -0.1], max: [2, 1]}\ngeometry:\n"
      "  - {type: wall_box, min: [0, -0.06], max: [2, 0]}\n"
      "  - {type: fluid_box, min: [0, 0], max: [2, 0.5], surface_wave: {amplitude: 0.02, wavelength: 2.0, "
      "progressive: true}}\n";
  const isph::Case c = isph::read_case_text(text, "test.yaml");
  const auto scene = isph::build_scene<2>(c);
  const auto& p = scene.particles;
  const double k = M_PI, d = 0.5, a = 0.02, omega = std::sqrt(9.81 * k * std::tanh(k * d));
  int checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!isph::is_fluid(p.kind[i])) continue;
    const double x = p.position[i][0], z = p.position[i][1];
    CHECK(p.velocity[i][0] == Approx(a * omega * std::cosh(k * z) / std::sinh(k * d) * std::cos(k * x)).margin(1e-14));
    CHECK(p.velocity[i][1] == Approx(a * omega * std::sinh(k * z) / std::sinh(k * d) * std::sin(k * x)).margin(1e-14));
    ++checked;
  }
  CHECK(checked > 2000);
  // With a velocity of its own the wave's velocity would be ambiguous: refused, naming the key.
  const std::string both = text.substr(0, text.size() - 3) + "}, velocity: [1, 0]}\n";
  CHECK_THROWS_WITH(isph::read_case_text(both, "test.yaml"), Contains("progressive"));
}
