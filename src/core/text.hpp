#pragma once
// Reading text that nobody vouches for: case files, time-series files, command-line values. Every reader of user
// text goes through these, so that the rules (a size limit, decimal numbers only, exact 64-bit integers, valid
// UTF-8, plain names, short messages) are written once.
#include <cstddef>
#include <cstdint>
#include <string>

namespace isph {

/// A value as a message shows it: at most `max` characters (then "..." and the full length), with control
/// characters and bytes that are not printable ASCII written as \n, \t or \xNN, so that one line of stderr stays
/// one short line whatever the input holds.
std::string shown(const std::string& value, std::size_t max = 40);

/// A decimal number, exactly as a person writes one: optional sign, digits with at most one decimal point, optional
/// exponent (1e-3, -2.5E+4, .5, 3.). Refused: hexadecimal (0x10, 0x1p-4), inf and nan, blanks, trailing text
/// ("0.01abc"), and values outside the range of a double (`out_of_range` is set). Returns false when refused.
bool parse_decimal(const std::string& text, double& value, bool* out_of_range = nullptr);

/// A decimal integer, read exactly as 64 bits: optional sign and digits only. `out_of_range` is set (and false
/// returned) for one that does not fit in 64 bits; anything else that is not such an integer returns false.
bool parse_int64(const std::string& text, std::int64_t& value, bool* out_of_range = nullptr);

/// Offset of the first byte that is not part of valid UTF-8 (overlong forms, surrogates and code points past
/// U+10FFFF count as invalid), or std::string::npos when all of `text` is valid.
std::size_t invalid_utf8_offset(const std::string& text);

/// Names that become directory names and CSV column headers (case, probe, gauge and wall group names): 1 to
/// max_name_length characters from A-Z a-z 0-9 _ . -, starting with a letter, a digit or '_'.
constexpr std::size_t max_name_length = 64;
bool is_plain_name(const std::string& name);
/// The rule above, for messages and docs.
const char* plain_name_rule();

/// The contents of the file at `path`, refused (InputError) when it is a directory, cannot be read, or is longer
/// than `limit` bytes. At most limit + 1 bytes are ever read, so /dev/zero or a huge file is refused at once.
/// `what` names the file in messages ("case file", "time series").
std::string read_limited_file(const std::string& path, std::size_t limit, const std::string& what);

/// "1 MiB", "16 MiB": a byte count for messages and docs.
std::string format_bytes(std::size_t bytes);

}  // namespace isph
