#include "solvers/simulation.hpp"

#include <petscsys.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/communicator.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/stage_log.hpp"
#include "geometry/scene.hpp"
#include "io/file_sync.hpp"
#include "io/output_directory.hpp"
#include "io/progress.hpp"
#include "io/restart.hpp"
#include "io/run_outputs.hpp"
#include "io/run_state.hpp"
#include "isph/version.hpp"
#include "solvers/isph_scheme.hpp"
#include "solvers/pressure_solver.hpp"
#include "solvers/riemann_scheme.hpp"
#include "solvers/time_step.hpp"
#include "solvers/wcsph_scheme.hpp"
#include "system/fluid_energy.hpp"
#include "system/particle_checks.hpp"
#include "system/particle_system.hpp"

namespace isph {

namespace fs = std::filesystem;

std::string output_directory(const Case& c, const RunOptions& options) {
  if (!options.out_dir.empty()) return options.out_dir;
  // A restart from a directory continues in it.
  if (!options.restart.empty() && fs::is_directory(options.restart)) return options.restart;
  if (!options.restart.empty()) return fs::path(options.restart).parent_path().parent_path().string();
  return "out/" + c.name;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <int Dim>
std::unique_ptr<Scheme<Dim>> make_scheme(const Case& c, ParticleSystem<Dim>& system, StageLog& log) {
  if (c.scheme == "wcsph") return std::make_unique<WcsphScheme<Dim>>(c, system, log);
  if (c.scheme == "riemann") return std::make_unique<RiemannScheme<Dim>>(c, system, log);
  return std::make_unique<IsphScheme<Dim>>(c, system, log);
}

template <int Dim>
class Simulation {
 public:
  Simulation(const Case& c, const RunOptions& options)
      : case_(c),
        dir_(output_directory(c, options)),
        options_(options),
        system_(c, build_scene<Dim>(c), Communicator(PETSC_COMM_WORLD)),
        neighbours_stage_(log_.add("neighbours", "isphNeighbours")),
        scheme_(make_scheme<Dim>(c, system_, log_)),
        output_stage_(log_.add("output", "isphOutput")) {
    // The weakly compressible schemes have no pressure solver, but a -ppe_ option given to them is checked all the
    // same: a bad option is refused whichever scheme the case chose (docs/usage.md), and `isph compare` hands the same
    // options to every run.
    if (c.scheme != "isph") {
      PressureSolver check(system_.comm.comm(), c.pressure_solver);
      if (options.warn_unused_ppe_options && ppe_options_given() && system_.comm.is_root())
        std::cerr << "isph: warning: scheme " << c.scheme
                  << " has no pressure solver: the -ppe_ options were checked but have no effect" << std::endl;
    }
    const bool restart = !options.restart.empty();
    if (restart) restore(options.restart);
    if (options.check_only) return;
    // Everything that can be refused has been read and checked by now: only now is the directory touched.
    prepare_output_directory(dir_, !restart, system_.comm);
    if (!restart) scheme_->start();
    if (system_.comm.is_root()) write_file_atomically(dir_ + "/config.yaml", case_to_yaml(c));
    outputs_ = std::make_unique<RunOutputs<Dim>>(dir_, c, system_, restart, state_);
    n_fluid_ = system_.global_count(Kind::fluid);
    n_wall_ = system_.global_count(Kind::fixed_wall) + system_.global_count(Kind::moving_wall);
  }

  /// The time loop: write what is due, choose dt, step, check, update neighbours, log.
  void run() {
    announce();
    ProgressLine progress(case_.time.end, options_.progress && system_.comm.is_root());
    const auto wall_start = std::chrono::steady_clock::now();
    const std::int64_t first_step = state_.step;
    double dt = 0.0;
    StepReport last;
    log_.time(neighbours_stage_, [&] { system_.update_neighbours(state_.step); });
    neighbours_current_ = true;
    try {
      while (true) {
        if (output_due()) {
          ensure_neighbours();
          log_.time(output_stage_, [&] { write_due_outputs(); });
        }
        if (reached(case_.time.end)) break;
        dt = step_towards(scheme_->time_step(), state_.time, std::min(state_.next_output, case_.time.end), case_.time,
                          state_.step + 1);
        const auto step_start = std::chrono::steady_clock::now();
        last = scheme_->step(state_.time, dt, state_.step + 1);
        neighbours_current_ = false;
        state_.time += dt;
        ++state_.step;
        delete_outside(check_particles(system_, case_.domain.outside == "delete", state_.step, state_.time));
        // A scheme that needs the list at r^n gets it here (reordering on schedule), inside the step's wall time.
        if (!scheme_->rebuilds_neighbours()) {
          log_.time(neighbours_stage_, [&] { system_.update_neighbours(state_.step); });
          neighbours_current_ = true;
        }
        log_step(dt, last, seconds_since(step_start));
        progress.update(state_.time, state_.step, dt, last.ksp_iterations);
        if (system_.comm.any(interrupt_requested())) {
          progress.finish(state_.time, state_.step, dt, last.ksp_iterations);
          ensure_neighbours();
          throw Interrupted(write_checkpoint());
        }
      }
    } catch (const RunError& e) {
      const std::string failed = write_failed_frame();
      progress.finish(state_.time, state_.step, dt, last.ksp_iterations);
      throw RunError(std::string(e.what()) + (failed.empty() ? "" : "; diagnostic frame written to " + failed));
    }
    progress.finish(state_.time, state_.step, dt, last.ksp_iterations);
    const double wall = seconds_since(wall_start);
    outputs_->flush();
    const std::int64_t steps = state_.step - first_step;
    write_summary(steps, wall);
    if (system_.comm.is_root())
      std::cout << "# done: " << steps << " steps to t = " << state_.time << " s in " << wall
                << " s wall time; mean PPE iterations " << (steps ? static_cast<double>(ksp_total_) / steps : 0.0)
                << ", max " << ksp_max_
                << (n_deleted_ ? "; " + std::to_string(n_deleted_) + " particles left the domain and were deleted"
                               : std::string())
                << "\n";
  }

 private:
  /// Times closer than this to an output or end time count as reaching it (round-off of the summed dt).
  double eps() const { return 1e-9 * std::min(case_.time.output_interval, case_.time.end); }
  bool reached(double t) const { return state_.time >= t - eps(); }

  bool output_due() const {
    return reached(state_.next_output) || reached(state_.next_probe) || reached(case_.time.end);
  }

  /// Outputs read neighbour sums at the present positions (probes, wall pressure, surface flags). A scheme that
  /// rebuilds its neighbours inside the step leaves them stale, and they are refreshed only when needed.
  void ensure_neighbours() {
    if (neighbours_current_) return;
    log_.time(neighbours_stage_, [&] { system_.refresh_neighbours(); });
    neighbours_current_ = true;
  }

  /// The frame and the probe, gauge and force samples due at the present time.
  void write_due_outputs() {
    const double t = state_.time, end = case_.time.end;
    if (reached(state_.next_output) || reached(end)) {
      const std::string name = frame_file_name("frame", state_.next_frame++);
      state_.next_output += case_.time.output_interval;
      while (state_.next_output <= t + eps()) state_.next_output += case_.time.output_interval;
      scheme_->prepare_output(t);
      outputs_->frame(name, system_, state_);
    }
    if (reached(state_.next_probe) || reached(end)) {
      outputs_->sample(system_, t);
      state_.next_probe = t + case_.output.probe_interval;
    }
  }

  void log_step(double dt, const StepReport& r, double step_seconds) {
    ksp_total_ += r.ksp_iterations;
    ksp_max_ = std::max(ksp_max_, r.ksp_iterations);
    const FluidEnergy energy = fluid_energy(system_);
    outputs_->log_step({state_.step, state_.time, dt, r.ksp_iterations, r.ksp_residual, n_fluid_,
                        system_.comm.sum(r.n_surface), step_seconds, system_.comm.sum(r.n_collisions),
                        system_.comm.sum(r.n_wall_contacts), energy.kinetic, energy.potential});
  }

  void delete_outside(std::int64_t removed) {
    if (removed == 0) return;
    n_deleted_ += removed;
    n_fluid_ -= removed;
    if (system_.comm.is_root())
      std::cerr << "\nisph: step " << state_.step << ", t = " << state_.time << " s: " << removed
                << " fluid particle(s) left the domain and were deleted (" << n_deleted_ << " so far)\n";
  }

  /// The configuration and the run's description, at start.
  void announce() const {
    if (!system_.comm.is_root()) return;
    if (options_.print_config) std::cout << "# resolved configuration\n" << case_to_yaml(case_);
    std::cout << "# isph " << version_string << ": " << case_.name << ", scheme " << scheme_->name() << ", " << n_fluid_
              << " fluid + " << n_wall_ << " wall particles, " << system_.comm.size() << " process(es), PPE "
              << scheme_->solver_description() << ", output in " << dir_ << "\n";
    if (!restart_from_.empty())
      std::cout << "# restarted from " << restart_from_ << " at t = " << state_.time << " s, step " << state_.step
                << "\n";
    std::cout << std::flush;
  }

  /// Replace the generated particles by a frame's and continue its clock.
  void restore(const std::string& restart) {
    auto [path, frame] = find_restart_frame<Dim>(restart);
    for (std::size_t i = 0; i < frame.particles.size(); ++i)
      if (frame.particles.group[i] >= static_cast<std::int32_t>(system_.groups.size()))
        throw IoError(path + ": particle id " + std::to_string(frame.particles.id[i]) + " belongs to wall group " +
                      std::to_string(frame.particles.group[i]) + ", but the case defines only " +
                      std::to_string(system_.groups.size()) + " (a different case file?)");
    system_.particles = std::move(frame.particles);
    // Every rank read the whole frame: keep this rank's share, on however many ranks this run has.
    system_.distribute();
    state_ = frame.state;
    state_.checkpoint = false;
    reschedule(state_, case_.time.output_interval, case_.output.probe_interval);
    start_time_ = state_.time;
    restart_from_ = path;
  }

  /// A frame marked as a checkpoint, written when a signal asked the run to stop; returns the message for the user.
  std::string write_checkpoint() {
    RunState checkpoint = state_;
    checkpoint.checkpoint = true;
    const std::string name = frame_file_name("checkpoint", state_.step);
    scheme_->prepare_output(state_.time);
    outputs_->extra_frame(name, system_, checkpoint);
    return "interrupted at step " + std::to_string(state_.step) + ", t = " + format_time(state_.time) +
           " s; checkpoint written to " + dir_ + "/frames/" + name + "; continue with: isph run " + case_.source +
           " --restart " + dir_;
  }

  /// Best effort: a diagnostic frame for inspection after a failure; returns its path ("" if it could not be
  /// written).
  std::string write_failed_frame() {
    try {
      system_.particles.remove_ghosts();
      return outputs_->extra_frame(frame_file_name("failed", state_.step), system_, state_);
    } catch (const std::exception&) {
      return "";
    }
  }

  /// The decomposition over the run (docs/output.md, summary.json extensions): every value the same on all ranks.
  nlohmann::ordered_json partition_summary() const {
    const auto& comm = system_.comm;
    const PartitionStats& st = system_.partition_stats();
    const auto& options = system_.decomposition().options();
    const double updates = static_cast<double>(std::max<std::int64_t>(st.updates, 1));
    const std::vector<std::int64_t> ghosts = comm.all_gather(std::vector<std::int64_t>{st.remote_ghosts});
    const std::vector<std::int64_t> peak = comm.all_gather(std::vector<std::int64_t>{st.max_remote_ghosts});
    nlohmann::ordered_json per_rank = nlohmann::ordered_json::array();
    for (const std::int64_t g : ghosts) per_rank.push_back(static_cast<double>(g) / updates);
    const std::vector<std::int64_t> owned =
        comm.all_gather(std::vector<std::int64_t>{static_cast<std::int64_t>(system_.n_owned())});
    return {{"method", "hilbert"},
            {"rebalance_threshold", options.rebalance_threshold},
            {"wall_weight", options.wall_weight},
            {"migration_steps", st.checks},
            {"rebalances", st.rebalances},
            {"migrated_particles", st.migrated},
            {"imbalance_mean", st.checks ? st.imbalance_sum / static_cast<double>(st.checks) : 1.0},
            {"imbalance_max", st.checks ? st.imbalance_max : 1.0},
            {"ghosts_per_step", comm.sum(st.remote_ghosts) / updates},
            {"ghosts_per_step_per_rank", per_rank},
            {"ghosts_max_per_rank", peak},
            {"owned_at_end", owned}};
  }

  void write_summary(std::int64_t steps, double wall) const {
    const auto& comm = system_.comm;
    nlohmann::ordered_json stages = nlohmann::ordered_json::object();
    nlohmann::ordered_json stages_per_rank = nlohmann::ordered_json::object();
    for (const auto& [name, seconds] : log_.totals()) {
      stages[name] = comm.max(seconds);
      stages_per_rank[name] = comm.all_gather(std::vector<double>{seconds});
    }
    const nlohmann::ordered_json partition = partition_summary();
    const nlohmann::ordered_json summary = {
        {"case", case_.name},
        {"scheme", scheme_->name()},
        {"dimension", Dim},
        {"n_particles", {{"fluid", n_fluid_}, {"wall", n_wall_}}},
        {"steps", steps},
        {"sim_time", state_.time},
        {"wall_seconds", wall},
        {"mean_dt", steps ? (state_.time - start_time_) / steps : 0.0},
        {"ksp_iterations", {{"mean", steps ? static_cast<double>(ksp_total_) / steps : 0.0}, {"max", ksp_max_}}},
        {"pressure_solver", scheme_->solver_description()},
        {"stage_seconds", stages},
        {"n_processes", comm.size()},
        {"stage_seconds_per_rank", stages_per_rank},
        {"partition", partition},
        {"deleted_particles", n_deleted_},
        {"restarted_from", restart_from_},
        {"isph_version", version_string}};
    if (comm.is_root()) write_file_atomically(dir_ + "/summary.json", summary.dump(2) + "\n");
  }

  static std::string format_time(double t) {
    std::ostringstream s;
    s << t;
    return s.str();
  }

  const Case& case_;
  std::string dir_;
  RunOptions options_;
  StageLog log_;
  ParticleSystem<Dim> system_;
  StageLog::Stage neighbours_stage_;
  std::unique_ptr<Scheme<Dim>> scheme_;
  StageLog::Stage output_stage_;
  std::unique_ptr<RunOutputs<Dim>> outputs_;
  RunState state_;
  double start_time_ = 0.0;
  std::string restart_from_;
  std::int64_t n_fluid_ = 0, n_wall_ = 0, n_deleted_ = 0;
  bool neighbours_current_ = false;  ///< the neighbour lists are those of the present positions
  std::int64_t ksp_total_ = 0, ksp_max_ = 0;
};

}  // namespace

void check_simulation(const Case& c, RunOptions options) {
  options.check_only = true;
  if (c.dimension == 2) {
    Simulation<2>(c, options);
  } else {
    Simulation<3>(c, options);
  }
}

void run_simulation(const Case& c, const RunOptions& options) {
  if (c.dimension == 2) {
    Simulation<2>(c, options).run();
  } else {
    Simulation<3>(c, options).run();
  }
}

}  // namespace isph
