#include "io/restart.hpp"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "core/error.hpp"
#include "core/text.hpp"
#include "io/csv_writer.hpp"

namespace isph {

namespace fs = std::filesystem;

namespace {

/// Index embedded in a frame file name (frame_000042.h5 -> 42), or -1: also for an index past 64 bits, which no
/// run writes (std::stoll would throw std::out_of_range, exit status 1, on a stray file in frames/).
std::int64_t file_index(const std::string& name, const std::string& prefix) {
  const std::regex pattern(prefix + "_([0-9]+)\\.h5");
  std::smatch m;
  std::int64_t index = -1;
  if (!std::regex_match(name, m, pattern) || !parse_int64(m[1], index)) return -1;
  return index;
}

}  // namespace

template <int Dim>
RestartPoint<Dim> find_restart_frame(const std::string& restart) {
  std::vector<std::string> candidates;
  if (fs::is_directory(restart)) {
    const std::string frames = restart + "/frames";
    if (!fs::is_directory(frames)) throw IoError(restart + ": no frames/ directory to restart from");
    for (const auto& entry : fs::directory_iterator(frames)) {
      const std::string name = entry.path().filename().string();
      if (file_index(name, "frame") >= 0 || file_index(name, "checkpoint") >= 0)
        candidates.push_back(entry.path().string());
    }
  } else {
    candidates.push_back(restart);
  }
  std::string last_error = restart + ": no frame to restart from";
  std::vector<std::pair<std::int64_t, std::string>> by_step;
  for (const auto& path : candidates) {
    try {
      by_step.emplace_back(read_frame<Dim>(path).state.step, path);
    } catch (const IoError& e) {
      last_error = e.what();  // an unreadable file (e.g. cut short by a crash) is skipped
    }
  }
  std::sort(by_step.begin(), by_step.end());
  if (by_step.empty()) throw IoError(last_error);
  RestartPoint<Dim> point{by_step.back().second, read_frame<Dim>(by_step.back().second)};
  if (!point.frame.restartable)
    throw IoError(point.path +
                  ": the frame lacks the restart data (datasets group, mass and reference_position, "
                  "attributes next_frame, next_output, next_probe); it was written by an older isph");
  return point;
}

template <int Dim>
std::vector<FrameInfo> trim_outputs_after(const std::string& dir, const RunState& state) {
  std::vector<std::pair<std::int64_t, std::string>> kept;
  for (const auto& entry : fs::directory_iterator(dir + "/frames")) {
    const std::string name = entry.path().filename().string();
    const std::int64_t frame = file_index(name, "frame");
    const std::int64_t checkpoint = std::max(file_index(name, "checkpoint"), file_index(name, "failed"));
    if (frame >= state.next_frame || checkpoint > state.step || entry.path().extension() == ".tmp") {
      fs::remove(entry.path());
    } else if (frame >= 0) {
      kept.emplace_back(frame, name);
    }
  }
  std::sort(kept.begin(), kept.end());
  std::vector<FrameInfo> frames;
  for (const auto& [index, name] : kept) {
    const FrameData<Dim> f = read_frame<Dim>(dir + "/frames/" + name);
    frames.push_back(FrameInfo{f.state.time, f.state.step, static_cast<std::int64_t>(f.particles.size()), name});
  }
  // Samples at the restart time itself are taken again by the continued run.
  for (const char* series : {"probes.csv", "gauges.csv", "forces.csv"})
    CsvWriter::keep_rows(dir + "/" + series, state.time, /*inclusive=*/false);
  CsvWriter::keep_rows(dir + "/log.csv", static_cast<double>(state.step), /*inclusive=*/true);
  return frames;
}

template RestartPoint<2> find_restart_frame<2>(const std::string&);
template RestartPoint<3> find_restart_frame<3>(const std::string&);
template std::vector<FrameInfo> trim_outputs_after<2>(const std::string&, const RunState&);
template std::vector<FrameInfo> trim_outputs_after<3>(const std::string&, const RunState&);

}  // namespace isph
