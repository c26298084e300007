#include "case/yaml_reader.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "case/yaml_guard.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace isph {

namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + shown(node.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
      return "an empty value";
    default:
      return "nothing";
  }
}

}  // namespace

YamlMapReader::YamlMapReader(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}

std::string YamlMapReader::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

int YamlMapReader::line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }

std::string YamlMapReader::where(const std::string& key) const {
  const std::string full = key_path(key);
  // A value from the command line has no line; name the override instead.
  for (const auto& o : source_->overridden)
    if (full == o || full.rfind(o + ".", 0) == 0) return "--set " + shown(o, 80);
  const YAML::Node& n = node_;
  int l = -1;
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key) l = it->first.Mark().line;
  }
  if (l < 0) l = n.Mark().line;
  return source_->file + (l >= 0 ? ":" + std::to_string(l + 1) : "");
}

void YamlMapReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key) + ": key '" + shown(key_path(key), 80) + "': " + message);
}

YAML::Node YamlMapReader::child(const std::string& key) const {
  used_.insert(key);
  const YAML::Node& n = node_;
  if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return n[key];
}

bool YamlMapReader::has(const std::string& key) const {
  const YAML::Node& n = node_;
  return n.IsMap() && n[key].IsDefined() && !n[key].IsNull();
}

std::string YamlMapReader::scalar(const std::string& key, const YAML::Node& node) const {
  if (!node.IsScalar()) fail(key, "got " + describe(node) + ", expected a single value");
  return node.Scalar();
}

double YamlMapReader::to_double(const std::string& key, const YAML::Node& node) const {
  const std::string s = scalar(key, node);
  double v = 0.0;
  bool out_of_range = false;
  if (!parse_decimal(s, v, &out_of_range)) {
    if (out_of_range) fail(key, "value '" + shown(s) + "' is out of the range of a double");
    fail(key, "value '" + shown(s) + "' is not a number (decimal notation, e.g. 0.01 or 1e-3)");
  }
  return v;
}

double YamlMapReader::get_double(const std::string& key, double fallback) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  return to_double(key, n);
}

double YamlMapReader::require_double(const std::string& key) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required (a number)");
  return to_double(key, n);
}

std::int64_t YamlMapReader::get_int(const std::string& key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  const std::string s = scalar(key, n);
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  std::int64_t v = 0;
  bool out_of_range = false;
  if (!parse_int64(s, v, &out_of_range) && !out_of_range)
    fail(key, "value '" + shown(s) + "' is not an integer (expected one in " + range + ")");
  if (out_of_range || v < lo || v > hi) fail(key, "value " + shown(s) + " is outside the accepted range " + range);
  return v;
}

bool YamlMapReader::get_bool(const std::string& key, bool fallback) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  const std::string s = scalar(key, n);
  static const std::map<std::string, bool> words = {{"true", true}, {"false", false}, {"yes", true},  {"no", false},
                                                    {"on", true},   {"off", false},   {"True", true}, {"False", false}};
  const auto it = words.find(s);
  if (it == words.end()) fail(key, "value '" + shown(s) + "' is not a boolean (expected true or false)");
  return it->second;
}

std::string YamlMapReader::get_string(const std::string& key, const std::string& fallback) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) return fallback;
  return scalar(key, n);
}

std::string YamlMapReader::require_string(const std::string& key) {
  const YAML::Node n = child(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required");
  return scalar(key, n);
}

std::string YamlMapReader::get_choice(const std::string& key, const std::string& fallback,
                                      const std::vector<std::string>& choices) {
  const std::string s = get_string(key, fallback);
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    fail(key, "value '" + shown(s) + "' is not one of: " + list);
  }
  return s;
}

std::vector<double> YamlMapReader::get_vector(const std::string& key, int n, const std::vector<double>& fallback) {
  const YAML::Node node = child(key);
  if (!node.IsDefined() || node.IsNull()) return fallback;
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(n))
    fail(key, "got " + describe(node) + (node.IsSequence() ? " of " + std::to_string(node.size()) : "") +
                  ", expected a list of " + std::to_string(n) + " numbers");
  std::vector<double> v;
  for (const auto& item : node) v.push_back(to_double(key, item));
  return v;
}

std::vector<double> YamlMapReader::require_vector(const std::string& key, int n) {
  if (!has(key)) {
    used_.insert(key);
    fail(key, "is required (a list of " + std::to_string(n) + " numbers)");
  }
  return get_vector(key, n, {});
}

std::vector<int> YamlMapReader::get_bool_vector(const std::string& key, int n, const std::vector<int>& fallback) {
  const YAML::Node node = child(key);
  if (!node.IsDefined() || node.IsNull()) return fallback;
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(n))
    fail(key, "got " + describe(node) + ", expected a list of " + std::to_string(n) + " booleans");
  std::vector<int> v;
  for (const auto& item : node) {
    const std::string s = scalar(key, item);
    if (s == "true" || s == "yes" || s == "on" || s == "True") {
      v.push_back(1);
    } else if (s == "false" || s == "no" || s == "off" || s == "False") {
      v.push_back(0);
    } else {
      fail(key, "value '" + shown(s) + "' is not a boolean (expected true or false)");
    }
  }
  return v;
}

YamlMapReader YamlMapReader::map(const std::string& key) {
  const YAML::Node n = child(key);
  if (n.IsDefined() && !n.IsNull() && !n.IsMap()) fail(key, "got " + describe(n) + ", expected a mapping");
  return YamlMapReader(n.IsDefined() && !n.IsNull() ? n : YAML::Node(YAML::NodeType::Map), key_path(key), source_);
}

std::vector<YamlMapReader> YamlMapReader::list_of_maps(const std::string& key) {
  const YAML::Node n = child(key);
  std::vector<YamlMapReader> items;
  if (!n.IsDefined() || n.IsNull()) return items;
  if (!n.IsSequence()) fail(key, "got " + describe(n) + ", expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = key_path(key) + "." + std::to_string(i);
    if (!n[i].IsMap()) {
      const int l = n[i].Mark().line;
      throw InputError(source_->file + (l >= 0 ? ":" + std::to_string(l + 1) : "") + ": key '" + shown(item_path, 80) +
                       "': got " + describe(n[i]) + ", expected a mapping");
    }
    items.emplace_back(n[i], item_path, source_);
  }
  return items;
}

void YamlMapReader::finish() const {
  const YAML::Node& n = node_;
  if (!n.IsMap()) return;
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const int l = it->first.Mark().line;
    const std::string at = source_->file + (l >= 0 ? ":" + std::to_string(l + 1) : "");
    if (!it->first.IsScalar()) throw InputError(at + ": a key in '" + path_ + "' is not a plain name");
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second) throw InputError(at + ": key '" + shown(key_path(key), 80) + "' is given twice");
    if (!used_.count(key)) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      throw InputError(where(key) + ": unknown key '" + shown(key_path(key), 80) + "'" +
                       (known.empty() ? "" : " (known keys here: " + known + ")"));
    }
  }
}

void apply_override(YAML::Node& root, const std::string& path, const std::string& value) {
  const std::string at = "--set " + shown(path, 80);
  if (path.empty()) throw InputError("--set needs key.path=value, got an empty key");
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw InputError(at + ": empty component in key path");
    parts.push_back(part);
  }
  // The value is YAML with the same guards as a case file; its key decides whether it may be a long list.
  const YAML::Node parsed = load_guarded_yaml(value, at, "the value", parts.back());
  YAML::Node cur = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(), ::isdigit);
    YAML::Node next;
    if (cur.IsSequence() && index) {
      // Read exactly, as 64 bits: an index too large for that is past the end of any list all the same.
      std::int64_t i = 0;
      if (!parse_int64(part, i) || i < 0 || static_cast<std::uint64_t>(i) >= cur.size())
        throw InputError(at + ": index " + shown(part) + " is past the end of a list of " + std::to_string(cur.size()) +
                         " (indices start at 0)");
      next = cur[static_cast<std::size_t>(i)];
    } else {
      if (!cur.IsMap() && !cur.IsNull() && cur.IsDefined())
        throw InputError(at + ": '" + shown(part) + "' is not inside a mapping");
      next = cur[part];
    }
    if (last) {
      next = parsed;
    } else {
      cur.reset(next);
    }
  }
}

}  // namespace isph
