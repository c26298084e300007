#pragma once
// Strict, typed reading of a YAML mapping. Every key read is remembered; finish() reports any key that was never
// read as "unknown key", with its line. Conversion failures name the file:line, the full key path, the value
// and what was expected. Values set from the command line (--set) are reported as "--set key" instead of a line.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace isph {

/// Where the YAML came from: the file name and the key paths overridden by --set.
struct YamlSource {
  std::string file;
  std::set<std::string> overridden;
};

class YamlMapReader {
 public:
  YamlMapReader(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source);

  bool has(const std::string& key) const;

  double get_double(const std::string& key, double fallback);
  double require_double(const std::string& key);
  /// An integer in [lo, hi], read exactly as a 64-bit value (no truncation), refused outside the range.
  std::int64_t get_int(const std::string& key, std::int64_t fallback, std::int64_t lo, std::int64_t hi);
  bool get_bool(const std::string& key, bool fallback);
  std::string get_string(const std::string& key, const std::string& fallback);
  std::string require_string(const std::string& key);
  /// A string restricted to `choices`.
  std::string get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
  /// A list of exactly `n` finite numbers.
  std::vector<double> get_vector(const std::string& key, int n, const std::vector<double>& fallback);
  std::vector<double> require_vector(const std::string& key, int n);

  /// A list of exactly `n` booleans, returned as 0/1.
  std::vector<int> get_bool_vector(const std::string& key, int n, const std::vector<int>& fallback);

  /// The node under `key` (marking it read), for structures the typed getters do not cover.
  YAML::Node raw(const std::string& key) { return child(key); }
  /// A finite number from a node found under `key` (for messages).
  double number(const std::string& key, const YAML::Node& node) const { return to_double(key, node); }

  /// A nested mapping (an empty one when the key is absent).
  YamlMapReader map(const std::string& key);
  /// A list of mappings (empty when absent).
  std::vector<YamlMapReader> list_of_maps(const std::string& key);

  /// Throws InputError for the first key that was never read, or a key given twice.
  void finish() const;

  /// "file:line" (or "--set key") for a key of this map, for messages.
  std::string where(const std::string& key) const;
  /// Full dotted path of a key.
  std::string key_path(const std::string& key) const;
  int line() const;

  /// Throw an InputError about `key`: "<where>: key '<path>': <message>".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node child(const std::string& key) const;
  std::string scalar(const std::string& key, const YAML::Node& node) const;
  double to_double(const std::string& key, const YAML::Node& node) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlSource> source_;
  mutable std::set<std::string> used_;
};

/// Apply a --set override "a.b.c=value" to a YAML tree (creating maps as needed; numeric parts index lists).
void apply_override(YAML::Node& root, const std::string& path, const std::string& value);

}  // namespace isph
