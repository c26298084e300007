#include "core/text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.hpp"

namespace isph {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::string shown(const std::string& value, std::size_t max) {
  std::string out;
  std::size_t k = 0;
  for (; k < value.size() && out.size() < max; ++k) {
    const auto c = static_cast<unsigned char>(value[k]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (k < value.size()) out += "... (" + std::to_string(value.size()) + " characters)";
  return out;
}

bool parse_decimal(const std::string& text, double& value, bool* out_of_range) {
  if (out_of_range) *out_of_range = false;
  // The grammar first, by hand: strtod alone would take hexadecimal, inf, nan and leading blanks.
  std::size_t k = 0, digits = 0;
  const std::size_t n = text.size();
  if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
  while (k < n && is_digit(text[k])) ++k, ++digits;
  if (k < n && text[k] == '.') {
    ++k;
    while (k < n && is_digit(text[k])) ++k, ++digits;
  }
  if (digits == 0) return false;
  if (k < n && (text[k] == 'e' || text[k] == 'E')) {
    ++k;
    if (k < n && (text[k] == '+' || text[k] == '-')) ++k;
    std::size_t exponent_digits = 0;
    while (k < n && is_digit(text[k])) ++k, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  if (k != n) return false;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  // ERANGE also flags underflow to a denormal or zero (1e-400), which is a faithful reading of a tiny number;
  // only overflow is refused.
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0)) {
    if (out_of_range) *out_of_range = true;
    return false;
  }
  value = v;
  return true;
}

bool parse_int64(const std::string& text, std::int64_t& value, bool* out_of_range) {
  if (out_of_range) *out_of_range = false;
  std::size_t k = 0;
  if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
  if (k == text.size()) return false;
  for (std::size_t j = k; j < text.size(); ++j)
    if (!is_digit(text[j])) return false;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    if (out_of_range) *out_of_range = true;
    return false;
  }
  value = v;
  return true;
}

std::size_t invalid_utf8_offset(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t k = 0;
  while (k < n) {
    const unsigned char c = s[k];
    std::size_t length = 0;
    std::uint32_t code = 0, min_code = 0;
    if (c < 0x80) {
      ++k;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      length = 2, code = c & 0x1F, min_code = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      length = 3, code = c & 0x0F, min_code = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      length = 4, code = c & 0x07, min_code = 0x10000;
    } else {
      return k;
    }
    if (k + length > n) return k;
    for (std::size_t j = 1; j < length; ++j) {
      if ((s[k + j] & 0xC0) != 0x80) return k;
      code = (code << 6) | (s[k + j] & 0x3F);
    }
    if (code < min_code || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return k;
    k += length;
  }
  return std::string::npos;
}

bool is_plain_name(const std::string& name) {
  if (name.empty() || name.size() > max_name_length) return false;
  for (std::size_t k = 0; k < name.size(); ++k) {
    const char c = name[k];
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c);
    if (!(alnum || c == '_' || (k > 0 && (c == '.' || c == '-')))) return false;
  }
  return true;
}

const char* plain_name_rule() {
  return "1 to 64 characters from A-Z a-z 0-9 _ . -, starting with a letter, a digit or _";
}

std::string format_bytes(std::size_t bytes) {
  if (bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string read_limited_file(const std::string& path, std::size_t limit, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw InputError(shown(path, 200) + ": cannot open the " + what + " (does it exist and is it readable?)");
  if (fs::is_directory(status)) throw InputError(shown(path, 200) + ": is a directory, not a " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(shown(path, 200) + ": cannot open the " + what + " (is it readable?)");
  // Read by chunks and stop one byte past the limit: no size from stat is trusted (a pipe or /dev/zero has none).
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= limit) {
    in.read(buffer, sizeof buffer);
    const std::streamsize got = in.gcount();
    if (got <= 0) break;
    text.append(buffer, std::min(static_cast<std::size_t>(got), limit + 1 - text.size()));
  }
  if (in.bad()) throw InputError(shown(path, 200) + ": error while reading the " + what);
  if (text.size() > limit)
    throw InputError(shown(path, 200) + ": the " + what + " is larger than the limit of " + format_bytes(limit) +
                     " (docs/usage.md, \"Limits\")");
  return text;
}

}  // namespace isph
