#pragma once
// Parsing YAML that nobody vouches for (a case file, a --set value) with bounded cost and a message that says
// what is wrong. Before yaml-cpp builds a tree, one streaming pass over its parser events refuses, at the event
// where it shows:
//
//   * a second document (a case file is one document; yaml-cpp would silently drop the rest);
//   * an explicit tag (!custom, !!str): tags are not part of the case-file schema;
//   * nesting deeper than max_yaml_depth (the schema needs 5 levels; yaml-cpp's own guard says "bad file");
//   * a list longer than max_fixed_list_length under any key but the four that hold lists of any length
//     (geometry, probes, gauges, points): gravity, min, max, position and the rest hold one number per axis, so a
//     gravity list of 10 million numbers is refused at its fourth, before its tree costs gigabytes.
//
// The bytes themselves are checked first: NUL bytes (binary), then UTF-8 validity.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace isph {

/// Nesting depth accepted in a case file: the schema's deepest value (geometry.0.motion.amplitude) is 5 levels
/// down; 16 leaves room for flow style and future keys while staying far below yaml-cpp's recursion limit.
constexpr int max_yaml_depth = 16;
/// Items accepted in a list whose length the schema fixes (one value per axis): at most 3 axes.
constexpr std::size_t max_fixed_list_length = 3;

/// Parse `text` into one YAML node after the checks above. `source` names it in messages (a file name, or
/// "--set key"), `what` says what it is ("the case file", "the value"); `root_key` is the key the text is the value of
/// ("" for a whole file; the last component of a
/// --set path), so that `--set geometry=[...]` may hold a list of any length. Throws InputError.
YAML::Node load_guarded_yaml(const std::string& text, const std::string& source, const std::string& what,
                             const std::string& root_key = "");

}  // namespace isph
