#pragma once
// A minimal JSON object builder for summary.json and metrics files (keys in insertion order, numbers with full
// precision, non-finite numbers written as null since JSON has no NaN).
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace isph {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& value) { return raw(key, quote(value)); }
  JsonObject& add(const std::string& key, const char* value) { return raw(key, quote(value)); }
  JsonObject& add(const std::string& key, double value) { return raw(key, number(value)); }
  JsonObject& add(const std::string& key, long long value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, long value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, int value) { return raw(key, std::to_string(value)); }
  JsonObject& add(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }
  JsonObject& add(const std::string& key, const JsonObject& value) { return raw(key, value.str()); }
  JsonObject& raw(const std::string& key, const std::string& json) {
    items_.emplace_back(key, json);
    return *this;
  }

  std::string str(int indent = 0) const {
    if (items_.empty()) return "{}";
    const std::string pad(indent + 2, ' ');
    std::string s = "{\n";
    for (std::size_t k = 0; k < items_.size(); ++k) {
      std::string v = items_[k].second;
      // Re-indent nested objects.
      std::string nested;
      for (char c : v) nested += c == '\n' ? std::string("\n") + std::string(indent + 2, ' ') : std::string(1, c);
      s += pad + quote(items_[k].first) + ": " + nested + (k + 1 < items_.size() ? ",\n" : "\n");
    }
    return s + std::string(indent, ' ') + "}";
  }

  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }

  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      switch (c) {
        case '"':
          q += "\\\"";
          break;
        case '\\':
          q += "\\\\";
          break;
        case '\n':
          q += "\\n";
          break;
        case '\t':
          q += "\\t";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            q += buf;
          } else {
            q += c;
          }
      }
    }
    return q + "\"";
  }

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

}  // namespace isph
