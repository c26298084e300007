#include "solvers/stage_log.hpp"

#include "core/error.hpp"

namespace isph {

namespace {
// Event names as -log_view prints them (it truncates long names, so keep them short).
constexpr std::array<const char*, static_cast<int>(Stage::count)> event_names = {
    "isphNeighbours", "isphFreeSurface", "isphPredict", "isphAssemblePPE", "isphSolvePPE",
    "isphCorrect",    "isphAdvance",     "isphShift",   "isphOutput"};
}  // namespace

StageLog::StageLog() {
  PetscClassId class_id;
  ISPH_PETSC(PetscClassIdRegister("isph", &class_id));
  for (int s = 0; s < static_cast<int>(Stage::count); ++s)
    ISPH_PETSC(PetscLogEventRegister(event_names[s], class_id, &events_[s]));
}

void StageLog::begin(Stage s) {
  const int k = static_cast<int>(s);
  started_[k] = std::chrono::steady_clock::now();
  PetscLogEventBegin(events_[k], 0, 0, 0, 0);
}

void StageLog::end(Stage s) {
  const int k = static_cast<int>(s);
  PetscLogEventEnd(events_[k], 0, 0, 0, 0);
  seconds_[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - started_[k]).count();
}

}  // namespace isph
