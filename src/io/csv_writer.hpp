#pragma once
// A CSV time series (probes.csv, log.csv, gauges.csv): a header, then one row per sample, numbers printed with
// full double precision. Only the root process writes; the file is flushed at every frame and when closed, so
// after a crash it holds every row up to the last frame.
#include <cstdio>
#include <string>
#include <vector>

namespace isph {

class CsvWriter {
 public:
  CsvWriter() = default;
  /// Open (truncate) `path` and write the header; `active` false makes every call a no-op (non-root ranks).
  /// With `append`, an existing file is continued instead (a restart; see keep_rows), provided its header is this
  /// one (an IoError naming the file otherwise); a missing or empty file gets the header.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, bool active, bool append = false);

  /// Rewrite the CSV file at `path` keeping the header and the rows whose first column is below `limit` (or equal
  /// to it when `inclusive`): what a restart from that time or step keeps of an earlier run.
  static void keep_rows(const std::string& path, double limit, bool inclusive);
  ~CsvWriter();
  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&& other) noexcept;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const std::vector<double>& values);
  void flush();

 private:
  void check(bool ok) const;
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace isph
