#include "core/stage_log.hpp"

#include "core/error.hpp"

namespace isph {

StageLog::StageLog() { ISPH_PETSC(PetscClassIdRegister("isph", &class_id_)); }

StageLog::Stage StageLog::add(const std::string& name, const std::string& event) {
  // A stage timed from two places (the neighbour update: by the driver between steps, by ISPH inside its step)
  // is registered by both and accumulates in one entry.
  for (std::size_t s = 0; s < names_.size(); ++s)
    if (names_[s] == name) return static_cast<Stage>(s);
  PetscLogEvent id = 0;
  ISPH_PETSC(PetscLogEventRegister(event.c_str(), class_id_, &id));
  names_.push_back(name);
  events_.push_back(id);
  seconds_.push_back(0.0);
  started_.emplace_back();
  return static_cast<Stage>(names_.size() - 1);
}

void StageLog::begin(Stage s) {
  started_[s] = std::chrono::steady_clock::now();
  ISPH_PETSC(PetscLogEventBegin(events_[s], 0, 0, 0, 0));
}

void StageLog::end(Stage s) {
  ISPH_PETSC(PetscLogEventEnd(events_[s], 0, 0, 0, 0));
  seconds_[s] += std::chrono::duration<double>(std::chrono::steady_clock::now() - started_[s]).count();
}

void StageLog::end_quietly(Stage s) noexcept {
  (void)PetscLogEventEnd(events_[s], 0, 0, 0, 0);
  seconds_[s] += std::chrono::duration<double>(std::chrono::steady_clock::now() - started_[s]).count();
}

std::vector<std::pair<std::string, double>> StageLog::totals() const {
  std::vector<std::pair<std::string, double>> t;
  for (std::size_t k = 0; k < names_.size(); ++k) t.emplace_back(names_[k], seconds_[k]);
  return t;
}

}  // namespace isph
