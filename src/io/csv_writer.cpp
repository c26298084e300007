#include "io/csv_writer.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/error.hpp"
#include "io/file_sync.hpp"

#include <cstdlib>
#include <fstream>

namespace isph {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, bool active, bool append)
    : path_(path) {
  if (!active) return;
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
  if (append) {
    // A restart continues the file only if it has this run's columns (a frame written by a version with other
    // log.csv columns, or a case with other probes, would otherwise get rows that do not match the header). An
    // empty or missing file is started afresh.
    std::string existing;
    if (std::ifstream in(path); in) std::getline(in, existing);
    if (!existing.empty() && existing != header)
      throw IoError(path + ": its columns '" + existing + "' are not this run's '" + header +
                    "'; restart into a new directory (--out) or with the case that wrote it");
    file_ = std::fopen(path.c_str(), "a");
    if (!file_) throw IoError(path + ": cannot open for appending: " + std::strerror(errno));
    if (existing.empty()) check(std::fputs((header + "\n").c_str(), file_) >= 0);
    return;
  }
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw IoError(path + ": cannot open for writing: " + std::strerror(errno));
  check(std::fputs((header + "\n").c_str(), file_) >= 0);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)), path_(std::move(other.path_)) {}

CsvWriter& CsvWriter::operator=(CsvWriter&& other) noexcept {
  if (this != &other) {
    if (file_) std::fclose(file_);
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

void CsvWriter::keep_rows(const std::string& path, double limit, bool inclusive) {
  std::ifstream in(path);
  if (!in) return;  // nothing was written before
  std::string line, kept;
  if (std::getline(in, line)) kept = line + "\n";
  while (std::getline(in, line)) {
    const double first = std::strtod(line.c_str(), nullptr);
    if (first < limit || (inclusive && first == limit)) kept += line + "\n";
  }
  write_file_atomically(path, kept);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (!file_) return;
  for (std::size_t k = 0; k < values.size(); ++k) check(std::fprintf(file_, k ? ",%.17g" : "%.17g", values[k]) > 0);
  check(std::fputc('\n', file_) != EOF);
}

void CsvWriter::flush() {
  if (file_) check(std::fflush(file_) == 0);
}

void CsvWriter::check(bool ok) const {
  if (!ok) throw IoError(path_ + ": write failed (disk full?): " + std::strerror(errno));
}

}  // namespace isph
