#pragma once
// One declaration per option. Every scalar key of the case-file sections (kernel, fluid, time, free_surface,
// pressure_solver, wcsph, collision, shifting, neighbours, domain, output) is declared once, in case_keys.cpp,
// with its type, the values it accepts and its meaning. Its default is the member initializer of the section
// struct in case.hpp, or, where the default depends on other keys (time.output_interval = time.end / 50), a rule
// written next to the declaration. From that one table
//
//   the case reader reads and checks the keys             read_declared_keys()
//   the case writer writes them back into config.yaml     write_declared_keys()
//   docs/case-files.md lists them                         declared_key_docs(), through tools/case_keys_doc
//                                                         (the ctest case_keys_doc fails when the page drifts)
//
// and tests/test_case_keys.cpp walks every declared key: read a non-default value, write, read again, same value.
// Keys with structure (the top-level keys, geometry blocks, probes, gauges, motions) are read by hand in
// case_reader.cpp.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "case/case.hpp"
#include "case/yaml_reader.hpp"

namespace isph {

/// A declared key as docs/case-files.md lists it.
struct DeclaredKey {
  std::string section;        ///< e.g. "time"
  std::string name;           ///< e.g. "cfl"; the full key is section.name
  std::string type;           ///< number, integer, boolean, string
  std::string default_value;  ///< as the docs show it, e.g. `0.25`, or a rule
  std::string allowed;        ///< e.g. [1e-6, 1], > 0, `tait`, `linear`
  std::string meaning;
  /// A valid value other than the default (as YAML text), which the round-trip test sets.
  std::string other_value;
};

/// Read every declared key into `c`, from the section mappings under `root`. Keys not given keep their defaults;
/// values are checked (InputError naming file:line and key). The section readers are kept in `sections` so that
/// the hand-written part of the reader can read further keys of the same sections before finish().
void read_declared_keys(YamlMapReader& root, Case& c, std::map<std::string, YamlMapReader>& sections);

/// Emit every declared key of `section` as `key: value` pairs of the open YAML map.
void write_declared_keys(const std::string& section, const Case& c, YAML::Emitter& e);

/// Every declared key, in declaration order, for the documentation and the round-trip test.
std::vector<DeclaredKey> declared_keys();

/// The accepted range [lo, hi] of a declared number (a range) or integer key, full path "section.name": for checks
/// of values that override the key from elsewhere (-ppe_ksp_rtol overrides pressure_solver.rtol).
std::pair<double, double> declared_range(const std::string& path);

/// The value of a declared key (full path "section.name") in `c`, as YAML text (for the round-trip test).
std::string declared_key_value(const Case& c, const std::string& path);

}  // namespace isph
