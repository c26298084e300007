#include "solvers/simulation.hpp"

#include <petscsys.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>

#include "core/communicator.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "geometry/scene.hpp"
#include "io/csv_writer.hpp"
#include "io/file_sync.hpp"
#include "io/frame_reader.hpp"
#include "io/frame_writer.hpp"
#include "io/json_writer.hpp"
#include "io/progress.hpp"
#include "io/run_state.hpp"
#include "io/xdmf_writer.hpp"
#include "isph/version.hpp"
#include "probes/pressure_probes.hpp"
#include "probes/wall_forces.hpp"
#include "probes/wave_gauges.hpp"
#include "solvers/isph_scheme.hpp"
#include "solvers/stage_log.hpp"
#include "solvers/wcsph_scheme.hpp"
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

/// Index embedded in a frame file name (frame_000042.h5 -> 42), or -1.
std::int64_t file_index(const std::string& name, const std::string& prefix) {
  const std::regex pattern(prefix + "_([0-9]+)\\.h5");
  std::smatch m;
  return std::regex_match(name, m, pattern) ? std::stoll(m[1]) : -1;
}

/// Create the output directories and prove they are writable before the run starts. A fresh run clears the outputs
/// an earlier run left in the same directory (they would otherwise mix with this run's); a restart keeps them.
void prepare_output_directory(const std::string& dir, bool fresh, const Communicator& comm) {
  std::string error;
  if (comm.is_root()) {
    try {
      fs::create_directories(dir + "/frames");
      const std::string probe = dir + "/.isph_write_test";
      std::ofstream test(probe);
      if (!(test << "ok") || !test.flush()) throw IoError("");
      test.close();
      fs::remove(probe);
      if (fresh) {
        for (const char* name : {"summary.json", "particles.xmf", "probes.csv", "gauges.csv", "forces.csv", "log.csv"})
          fs::remove(dir + "/" + name);
        for (const auto& entry : fs::directory_iterator(dir + "/frames")) {
          const std::string name = entry.path().filename().string();
          const bool ours =
              (name.rfind("frame_", 0) == 0 || name.rfind("failed_", 0) == 0 || name.rfind("checkpoint_", 0) == 0) &&
              (entry.path().extension() == ".h5" || entry.path().extension() == ".tmp");
          if (ours) fs::remove(entry.path());
        }
      }
    } catch (const std::exception&) {
      error = dir +
              ": the output directory cannot be created or written (check the path and permissions, or "
              "choose another with --out)";
    }
  }
  if (comm.any(!error.empty())) throw IoError(error.empty() ? dir + ": output directory not writable" : error);
}

/// The frame a restart continues from: the named file, or the newest complete frame or checkpoint (by step) in
/// the directory's frames/ that reads back. Throws IoError when there is none.
template <int Dim>
std::pair<std::string, FrameData<Dim>> find_restart_frame(const std::string& restart) {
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
  const std::string path = by_step.back().second;
  FrameData<Dim> frame = read_frame<Dim>(path);
  if (!frame.restartable)
    throw IoError(path +
                  ": the frame lacks the restart data (datasets group, mass and reference_position, "
                  "attributes next_frame, next_output, next_probe); it was written by an older isph");
  return {path, std::move(frame)};
}

template <int Dim>
class Simulation {
 public:
  Simulation(const Case& c, const RunOptions& options)
      : case_(c),
        dir_(output_directory(c, options)),
        options_(options),
        system_(c, build_scene<Dim>(c), Communicator(PETSC_COMM_WORLD)),
        probes_(c.probes, system_.groups),
        gauges_(c.gauges, system_.groups) {
    const bool restart = !options.restart.empty();
    if (restart) restore(options.restart);
    prepare_output_directory(dir_, !restart, system_.comm);
    if (c.scheme == "wcsph") {
      scheme_ = std::make_unique<WcsphScheme<Dim>>(c, system_, log_);
    } else {
      scheme_ = std::make_unique<IsphScheme<Dim>>(c, system_, log_);
    }
    if (!restart) scheme_->start();
    const bool root = system_.comm.is_root();
    if (root) write_file_atomically(dir_ + "/config.yaml", case_to_yaml(c));
    xdmf_ = std::make_unique<XdmfWriter>(dir_ + "/particles.xmf", "frames", Dim);
    if (restart && root) continue_outputs();
    std::vector<std::string> probe_columns{"time"}, gauge_columns{"time"};
    for (const auto& n : probes_.names()) probe_columns.push_back(n);
    for (const auto& n : gauges_.names()) gauge_columns.push_back(n);
    probe_csv_ = CsvWriter(dir_ + "/probes.csv", probe_columns, root, restart);
    if (gauges_.size() > 0) gauge_csv_ = CsvWriter(dir_ + "/gauges.csv", gauge_columns, root, restart);
    std::vector<std::string> force_columns{"time"};
    for (const auto& n : wall_force_columns(system_)) force_columns.push_back(n);
    if (!system_.groups.empty()) force_csv_ = CsvWriter(dir_ + "/forces.csv", force_columns, root, restart);
    log_csv_ =
        CsvWriter(dir_ + "/log.csv",
                  {"step", "time", "dt", "ksp_iterations", "ksp_residual", "n_fluid", "n_surface", "step_seconds"},
                  root, restart);
    n_fluid_ = system_.global_count(Kind::fluid);
    n_wall_ = system_.global_count(Kind::fixed_wall) + system_.global_count(Kind::moving_wall);
  }

  void run() {
    const auto& comm = system_.comm;
    const double end = case_.time.end;
    const double out_dt = case_.time.output_interval;
    // Times closer than this to an output or end time count as reaching it (round-off of the summed dt).
    const double eps = 1e-9 * std::min(out_dt, end);
    if (comm.is_root()) {
      if (options_.print_config) std::cout << "# resolved configuration\n" << case_to_yaml(case_);
      std::cout << "# isph " << version_string << ": " << case_.name << ", scheme " << scheme_->name() << ", "
                << n_fluid_ << " fluid + " << n_wall_ << " wall particles, " << comm.size() << " process(es), PPE "
                << scheme_->solver_description() << ", output in " << dir_ << "\n";
      if (!restart_from_.empty())
        std::cout << "# restarted from " << restart_from_ << " at t = " << state_.time << " s, step " << state_.step
                  << "\n";
      std::cout << std::flush;
    }
    ProgressLine progress(end, options_.progress && comm.is_root());
    const auto wall_start = std::chrono::steady_clock::now();
    const std::int64_t first_step = state_.step;
    double dt = 0.0;
    StepReport last;
    {
      StageTimer timer(log_, Stage::neighbours);
      system_.update_neighbours(state_.step);
    }
    try {
      while (true) {
        const double t = state_.time;
        if (t >= state_.next_output - eps || t >= end - eps) {
          StageTimer timer(log_, Stage::output);
          const std::string name = frame_file_name("frame", state_.next_frame++);
          state_.next_output += out_dt;
          while (state_.next_output <= t + eps) state_.next_output += out_dt;
          write_frame_and_flush(name);
        }
        if (t >= state_.next_probe - eps || t >= end - eps) {
          StageTimer timer(log_, Stage::output);
          sample_probes(t);
          state_.next_probe = t + case_.output.probe_interval;
        }
        if (t >= end - eps) break;

        dt = choose_time_step(t, std::min(state_.next_output, end));
        const auto step_start = std::chrono::steady_clock::now();
        last = scheme_->step(t, dt, state_.step + 1);
        state_.time = t + dt;
        ++state_.step;
        check_state();
        {
          StageTimer timer(log_, Stage::neighbours);
          system_.update_neighbours(state_.step);
        }
        const double step_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start).count();
        ksp_total_ += last.ksp_iterations;
        ksp_max_ = std::max(ksp_max_, last.ksp_iterations);
        log_csv_.row({static_cast<double>(state_.step), state_.time, dt, static_cast<double>(last.ksp_iterations),
                      last.ksp_residual, static_cast<double>(n_fluid_), static_cast<double>(comm.sum(last.n_surface)),
                      step_seconds});
        progress.update(state_.time, state_.step, dt, last.ksp_iterations);
        if (comm.any(interrupt_requested())) {
          progress.finish(state_.time, state_.step, dt, last.ksp_iterations);
          throw Interrupted(write_checkpoint());
        }
      }
    } catch (const RunError& e) {
      const std::string failed = write_failed_frame();
      progress.finish(state_.time, state_.step, dt, last.ksp_iterations);
      throw RunError(std::string(e.what()) + (failed.empty() ? "" : "; diagnostic frame written to " + failed));
    }
    progress.finish(state_.time, state_.step, dt, last.ksp_iterations);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    probe_csv_.flush();
    gauge_csv_.flush();
    force_csv_.flush();
    log_csv_.flush();
    const std::int64_t steps = state_.step - first_step;
    write_summary(steps, wall);
    if (comm.is_root())
      std::cout << "# done: " << steps << " steps to t = " << state_.time << " s in " << wall
                << " s wall time; mean PPE iterations " << (steps ? static_cast<double>(ksp_total_) / steps : 0.0)
                << ", max " << ksp_max_
                << (n_deleted_ ? "; " + std::to_string(n_deleted_) + " particles left the domain and were deleted"
                               : std::string())
                << "\n";
  }

 private:
  /// Replace the generated particles by a frame's and continue its clock.
  void restore(const std::string& restart) {
    auto [path, frame] = find_restart_frame<Dim>(restart);
    for (std::size_t i = 0; i < frame.particles.size(); ++i)
      if (frame.particles.group[i] >= static_cast<std::int32_t>(system_.groups.size()))
        throw IoError(path + ": particle id " + std::to_string(frame.particles.id[i]) + " belongs to wall group " +
                      std::to_string(frame.particles.group[i]) + ", but the case defines only " +
                      std::to_string(system_.groups.size()) + " (a different case file?)");
    // Each process keeps the particles it owns; without MPI partitioning that is all of them on every rank, so
    // restarts run on one process (docs/usage.md).
    if (system_.comm.size() > 1)
      throw InputError("--restart: restarting on more than one process is not supported yet");
    system_.particles = std::move(frame.particles);
    state_ = frame.state;
    state_.checkpoint = false;
    start_time_ = state_.time;
    restart_from_ = path;
  }

  /// On a restart: drop the outputs written after the restart point, so that the continued run produces exactly
  /// what the uninterrupted run would have.
  void continue_outputs() {
    std::vector<std::pair<std::int64_t, std::string>> kept;
    for (const auto& entry : fs::directory_iterator(dir_ + "/frames")) {
      const std::string name = entry.path().filename().string();
      const std::int64_t frame = file_index(name, "frame");
      const std::int64_t checkpoint = std::max(file_index(name, "checkpoint"), file_index(name, "failed"));
      if (frame >= state_.next_frame || checkpoint > state_.step || entry.path().extension() == ".tmp") {
        fs::remove(entry.path());
      } else if (frame >= 0) {
        kept.emplace_back(frame, name);
      }
    }
    std::sort(kept.begin(), kept.end());
    std::vector<FrameInfo> frames;
    for (const auto& [index, name] : kept) {
      const FrameData<Dim> f = read_frame<Dim>(dir_ + "/frames/" + name);
      frames.push_back(FrameInfo{f.state.time, f.state.step, static_cast<std::int64_t>(f.particles.size()), name});
    }
    xdmf_->reset(frames);
    // Samples at the restart time itself are taken again by the continued run.
    CsvWriter::keep_rows(dir_ + "/probes.csv", state_.time, false);
    CsvWriter::keep_rows(dir_ + "/gauges.csv", state_.time, false);
    CsvWriter::keep_rows(dir_ + "/forces.csv", state_.time, false);
    CsvWriter::keep_rows(dir_ + "/log.csv", static_cast<double>(state_.step), true);
  }

  double choose_time_step(double t, double next_stop) const {
    double dt = scheme_->time_step();
    const double to_stop = next_stop - t;
    // Land exactly on output times without a sliver of a step: split the remainder in two when it is less than
    // two steps.
    if (to_stop <= dt) {
      dt = to_stop;
    } else if (to_stop < 2.0 * dt) {
      dt = 0.5 * to_stop;
    }
    if (!(dt >= case_.time.dt_min)) {
      std::ostringstream msg;
      msg << "step " << state_.step + 1 << ", t = " << t << " s: the time step " << dt
          << " s fell below time.dt_min = " << case_.time.dt_min << " s (the flow is blowing up, or dt_min is too "
          << "large)";
      throw RunError(msg.str());
    }
    return dt;
  }

  /// NaN/Inf in any field stops the run with the particle named; so does a fluid particle outside the domain,
  /// unless domain.outside is "delete", which removes it and counts it.
  void check_state() {
    auto& p = system_.particles;
    std::string problem;
    std::vector<char> keep;
    std::int64_t n_outside = 0;
    for (std::size_t i = 0; i < system_.n_owned() && problem.empty(); ++i) {
      const bool finite = p.position[i].allFinite() && p.velocity[i].allFinite() && std::isfinite(p.pressure[i]) &&
                          std::isfinite(p.density[i]);
      std::ostringstream msg;
      if (!finite) {
        msg << "particle id " << p.id[i] << " has a non-finite field (position " << p.position[i].transpose()
            << ", velocity " << p.velocity[i].transpose() << ", pressure " << p.pressure[i] << ")";
        problem = msg.str();
      } else if (!system_.inside_domain(p.position[i])) {
        if (case_.domain.outside == "delete" && is_fluid(p.kind[i])) {
          if (keep.empty()) keep.assign(system_.n_owned(), 1);
          keep[i] = 0;
          ++n_outside;
          continue;
        }
        msg << "particle id " << p.id[i] << " left the domain at (" << p.position[i].transpose() << "); domain is ("
            << system_.domain.lo.transpose() << ") - (" << system_.domain.hi.transpose()
            << ") (set domain.outside: delete to remove such particles and go on)";
        problem = msg.str();
      }
    }
    if (system_.comm.any(!problem.empty())) {
      std::ostringstream msg;
      msg << "step " << state_.step << ", t = " << state_.time
          << " s: " << (problem.empty() ? "a particle on another process failed" : problem);
      throw RunError(msg.str());
    }
    if (system_.comm.sum(n_outside) > 0) {
      p.remove_ghosts();
      p.compact(keep.empty() ? std::vector<char>(system_.n_owned(), 1) : keep);
      const std::int64_t removed = system_.comm.sum(n_outside);
      n_deleted_ += removed;
      n_fluid_ -= removed;
      if (system_.comm.is_root())
        std::cerr << "\nisph: step " << state_.step << ", t = " << state_.time << " s: " << removed
                  << " fluid particle(s) left the domain and were deleted (" << n_deleted_ << " so far)\n";
    }
  }

  void write_frame_and_flush(const std::string& name) {
    scheme_->prepare_output(state_.time);
    if (case_.output.frames) {
      const FrameInfo info = write_frame(dir_ + "/frames", name, system_.particles, state_, system_.comm);
      if (system_.comm.is_root()) xdmf_->add(info);
    }
    probe_csv_.flush();
    gauge_csv_.flush();
    force_csv_.flush();
    log_csv_.flush();
  }

  void sample_probes(double t) {
    if (probes_.size() > 0) {
      const std::vector<double> values = probes_.sample(system_, t);
      std::vector<double> row{t};
      row.insert(row.end(), values.begin(), values.end());
      probe_csv_.row(row);
    }
    if (gauges_.size() > 0) {
      const std::vector<double> values = gauges_.sample(system_, t);
      std::vector<double> row{t};
      row.insert(row.end(), values.begin(), values.end());
      gauge_csv_.row(row);
    }
    if (!system_.groups.empty()) {
      const std::vector<double> values = wall_forces(system_, t);
      std::vector<double> row{t};
      row.insert(row.end(), values.begin(), values.end());
      force_csv_.row(row);
    }
  }

  /// A frame marked as a checkpoint, written when a signal asked the run to stop; returns the message for the user.
  std::string write_checkpoint() {
    RunState checkpoint = state_;
    checkpoint.checkpoint = true;
    const std::string name = frame_file_name("checkpoint", state_.step);
    scheme_->prepare_output(state_.time);
    write_frame(dir_ + "/frames", name, system_.particles, checkpoint, system_.comm);
    probe_csv_.flush();
    gauge_csv_.flush();
    force_csv_.flush();
    log_csv_.flush();
    std::ostringstream msg;
    msg << "interrupted at step " << state_.step << ", t = " << state_.time << " s; checkpoint written to " << dir_
        << "/frames/" << name << "; continue with: isph run " << case_.source << " --restart " << dir_;
    return msg.str();
  }

  /// Best effort: a diagnostic frame for inspection after a failure; returns its path ("" if it could not be
  /// written).
  std::string write_failed_frame() {
    try {
      const std::string name = frame_file_name("failed", state_.step);
      system_.particles.remove_ghosts();
      write_frame(dir_ + "/frames", name, system_.particles, state_, system_.comm);
      probe_csv_.flush();
      gauge_csv_.flush();
      force_csv_.flush();
      log_csv_.flush();
      return dir_ + "/frames/" + name;
    } catch (const std::exception&) {
      return "";
    }
  }

  void write_summary(std::int64_t steps, double wall) {
    const auto& comm = system_.comm;
    JsonObject stages;
    for (int k = 0; k < static_cast<int>(Stage::count); ++k)
      stages.add(stage_names[k], comm.max(log_.seconds(static_cast<Stage>(k))));
    JsonObject particles;
    particles.add("fluid", static_cast<long long>(n_fluid_)).add("wall", static_cast<long long>(n_wall_));
    JsonObject ksp;
    ksp.add("mean", steps ? static_cast<double>(ksp_total_) / steps : 0.0).add("max", static_cast<long long>(ksp_max_));
    JsonObject summary;
    summary.add("case", case_.name)
        .add("scheme", scheme_->name())
        .add("dimension", Dim)
        .add("n_particles", particles)
        .add("steps", static_cast<long long>(steps))
        .add("sim_time", state_.time)
        .add("wall_seconds", wall)
        .add("mean_dt", steps ? (state_.time - start_time_) / steps : 0.0)
        .add("ksp_iterations", ksp)
        .add("pressure_solver", scheme_->solver_description())
        .add("stage_seconds", stages)
        .add("n_processes", comm.size())
        .add("deleted_particles", static_cast<long long>(n_deleted_))
        .add("restarted_from", restart_from_)
        .add("isph_version", version_string);
    if (comm.is_root()) write_file_atomically(dir_ + "/summary.json", summary.str() + "\n");
  }

  const Case& case_;
  std::string dir_;
  RunOptions options_;
  StageLog log_;
  ParticleSystem<Dim> system_;
  PressureProbes<Dim> probes_;
  WaveGauges<Dim> gauges_;
  std::unique_ptr<Scheme<Dim>> scheme_;
  std::unique_ptr<XdmfWriter> xdmf_;
  CsvWriter probe_csv_, gauge_csv_, force_csv_, log_csv_;
  RunState state_;
  double start_time_ = 0.0;
  std::string restart_from_;
  std::int64_t n_fluid_ = 0, n_wall_ = 0, n_deleted_ = 0;
  std::int64_t ksp_total_ = 0, ksp_max_ = 0;
};

}  // namespace

void run_simulation(const Case& c, const RunOptions& options) {
  if (c.dimension == 2) {
    Simulation<2>(c, options).run();
  } else {
    Simulation<3>(c, options).run();
  }
}

}  // namespace isph
