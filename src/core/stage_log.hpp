#pragma once
// The stages of a time step as PETSc log events, so that `-log_view` prints the cost of each, plus our own
// wall-clock totals per stage for summary.json (available without -log_view).
//
// Each part of a run registers the stages it has: the driver `neighbours` and `output`, a scheme the stages of its
// own algorithm (IsphScheme: free_surface, predict, ...; weakly compressible schemes: equation_of_state, rates, ...). A
// stage is timed by wrapping the call:
//
//     log.time(stages.predict, [&] { predict(t, dt); });
#include <petscsys.h>

#include <chrono>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace isph {

class StageLog {
 public:
  /// A registered stage: its index in this log.
  using Stage = int;

  StageLog();

  /// Register a stage. `name` is its key in summary.json's stage_seconds; `event` its PETSc log event name
  /// (-log_view truncates long names, so keep them short: isphPredict). A name registered before returns the
  /// same stage.
  Stage add(const std::string& name, const std::string& event);

  /// Run f() as stage s and return what it returns.
  template <class F>
  decltype(auto) time(Stage s, F&& f) {
    begin(s);
    try {
      if constexpr (std::is_void_v<std::invoke_result_t<F>>) {
        std::forward<F>(f)();
        end(s);
      } else {
        decltype(auto) result = std::forward<F>(f)();
        end(s);
        return result;
      }
    } catch (...) {
      end_quietly(s);  // the run is failing: keep PETSc's event nesting balanced, report the original error
      throw;
    }
  }

  /// (name, seconds on this process) of every stage, in the order they were registered.
  std::vector<std::pair<std::string, double>> totals() const;

 private:
  void begin(Stage s);
  void end(Stage s);
  void end_quietly(Stage s) noexcept;

  PetscClassId class_id_ = 0;
  std::vector<std::string> names_;
  std::vector<PetscLogEvent> events_;
  std::vector<double> seconds_;
  std::vector<std::chrono::steady_clock::time_point> started_;
};

}  // namespace isph
