// The declared case-file keys (src/case/case_keys.hpp): every one is read, written back and read again with the
// same value; every case file in cases/ survives read -> write -> read -> write unchanged; and the declarations
// are complete (each has a type, a default, a meaning and a valid non-default value).
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>

#include "case/case.hpp"
#include "case/case_keys.hpp"
#include "core/error.hpp"

#ifndef ISPH_SOURCE_DIR
#error "ISPH_SOURCE_DIR must name the source tree (tests/CMakeLists.txt defines it)"
#endif

namespace {

const std::string base_text =
    "name: t\n"
    "particle_spacing: 0.01\n"
    "time: {end: 1.0}\n"
    "geometry:\n"
    "  - {type: tank, min: [0, 0], max: [0.3, 0.3], open_top: true}\n"
    "  - {type: fluid_box, min: [0, 0], max: [0.3, 0.2]}\n";

}  // namespace

TEST_CASE("every declared key reads, writes and reads back with the same non-default value", "[case_keys]") {
  const auto keys = isph::declared_keys();
  REQUIRE(keys.size() >= 36);  // the 36 scalar keys of the sections when the table was introduced
  const isph::Case defaults = isph::read_case_text(base_text, "t.yaml");
  for (const auto& k : keys) {
    const std::string path = k.section + "." + k.name;
    INFO("key " << path << " = " << k.other_value);
    const isph::Case set = isph::read_case_text(base_text, "t.yaml", {{path, k.other_value}});
    const std::string value = isph::declared_key_value(set, path);
    // The value given must be the value read: otherwise the round trip below proves nothing.
    CHECK(value != isph::declared_key_value(defaults, path));
    const isph::Case again = isph::read_case_text(isph::case_to_yaml(set), "config.yaml");
    CHECK(isph::declared_key_value(again, path) == value);
  }
}

TEST_CASE("every declared key is documented: type, default, meaning and a valid other value", "[case_keys]") {
  std::set<std::string> seen;
  for (const auto& k : isph::declared_keys()) {
    const std::string path = k.section + "." + k.name;
    INFO("key " << path);
    CHECK(seen.insert(path).second);  // declared once
    CHECK(!k.type.empty());
    CHECK(!k.default_value.empty());
    CHECK(k.meaning.size() > 10);
    CHECK(!k.other_value.empty());
  }
  CHECK_THROWS_AS(isph::declared_key_value(isph::Case(), "time.ends"), isph::InputError);
}

TEST_CASE("a key outside its declared range is refused with the range in the message", "[case_keys]") {
  const auto refused = [](const std::string& path, const std::string& value) {
    try {
      isph::read_case_text(base_text, "t.yaml", {{path, value}});
    } catch (const isph::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(refused("time.cfl", "2"), Catch::Contains("time.cfl") && Catch::Contains("[1e-6, 1]"));
  CHECK_THAT(refused("pressure_solver.max_iterations", "4294967297"),
             Catch::Contains("max_iterations") && Catch::Contains("[1, 1000000]"));
  CHECK_THAT(refused("neighbours.reorder_interval", "4294967296"), Catch::Contains("reorder_interval"));
  CHECK_THAT(refused("pressure_solver.reuse_preconditioner", "4294967301"), Catch::Contains("[1, 1000]"));
  CHECK_THAT(refused("dimension", "4294967298"), Catch::Contains("dimension") && Catch::Contains("[2, 3]"));
  CHECK_THAT(refused("fluid.density", "0"), Catch::Contains("must be positive"));
  CHECK_THAT(refused("time.dt_max", "-1"), Catch::Contains("must not be negative"));
}

TEST_CASE("every case file survives read, write, read, write unchanged", "[case_keys]") {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ISPH_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string path = entry.path().string();
    INFO("case " << path);
    const std::string first = isph::case_to_yaml(isph::read_case(path));
    // Read back under the same name, as `isph run` would read a config.yaml placed beside the case.
    const std::string second = isph::case_to_yaml(isph::read_case_text(first, path));
    CHECK(first == second);
    ++n;
  }
  CHECK(n >= 10);
}
