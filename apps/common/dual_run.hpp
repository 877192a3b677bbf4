#pragma once
// The files and the time loop of an app that advances a DualHydroState:
// DIR/snapshot_*.h5 + .xmf with the series DIR/snapshot.xmf, and
// DIR/restart_<step>.hprst holding everything the stepper carries between
// steps (both point sets, both neighbor lists, the last dt, the output
// schedule, and the app's own scalars), so a restarted run repeats the
// original bit for bit.

#include "output_schedule.hpp"
#include "restart_setup.hpp"

#include <hullpoint/core/error.hpp>
#include <hullpoint/io/atomic_file.hpp>
#include <hullpoint/io/json_summary.hpp>
#include <hullpoint/io/particle_restart.hpp>
#include <hullpoint/io/particle_snapshot.hpp>
#include <hullpoint/io/progress.hpp>
#include <hullpoint/io/restart.hpp>
#include <hullpoint/io/snapshot.hpp>
#include <hullpoint/kernels/dual_hydro.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <regex>
#include <string>
#include <vector>

namespace hullpoint::app {

inline std::string restart_file_name(std::int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "restart_%08lld.hprst", static_cast<long long>(step));
  return buf;
}

// Matches every name restart_file_name makes.
inline const std::regex& restart_file_pattern() {
  static const std::regex pattern(R"(restart_[0-9]+\.hprst)");
  return pattern;
}

template <class Geometry, class Mem>
class DualRunFiles {
 public:
  using State = DualHydroState<Geometry, Mem>;
  // put_extra adds the app's scalars (setup values, initial energies) to
  // each restart file.
  DualRunFiles(std::string app, std::filesystem::path dir, OutputSchedule schedule,
               std::function<void(io::RestartData&)> put_extra)
      : app_(std::move(app)),
        dir_(std::move(dir)),
        schedule_(schedule),
        put_extra_(std::move(put_extra)),
        series_(dir_, "snapshot") {}

  // Reads a restart into y (state, lists, step, time, last dt) and the
  // schedule; the snapshot series forgets what came after it. check(file)
  // runs first (the app's setup comparison), so a file that fails it
  // changes nothing and writes nothing. Returns the file's data for the
  // app's own scalars.
  io::RestartData resume(const std::filesystem::path& file, State& y,
                         const std::function<void(const io::RestartData&)>& check = {}) {
    auto r = io::read_restart(file, {app_, Geometry::name, Geometry::dim});
    if (check) check(r);
    io::get_particles<Geometry>(r, y.stress, y.velocity);
    y.stress_to_vel = io::get_neighbor_list<Mem>(r, "stress_to_vel", y.stress.size());
    y.vel_to_stress = io::get_neighbor_list<Mem>(r, "vel_to_stress", y.velocity.size());
    y.steps = r.step;
    y.t = r.time;
    y.dt_last = r.scalar("dt_previous");
    schedule_.get(r);
    series_.resume(y.steps);
    return r;
  }

  // resume with the app's setup check, as bad input: a restart that cannot
  // be read, or one for another app or deck, prints its message and returns
  // false, having changed and written nothing. read_extra(r) reads the
  // app's own scalars under the same rule.
  template <class ReadExtra>
  bool resume_checked(const std::filesystem::path& file, State& y, const std::vector<SetupValue>& setup,
                      const std::string& deck, ReadExtra&& read_extra) {
    try {
      read_extra(resume(file, y, [&](const io::RestartData& r) { check_setup(r, setup, deck); }));
      return true;
    } catch (const Error& e) {
      std::fprintf(stderr, "%s: %s\n", app_.c_str(), e.what());
      return false;
    }
  }

  // A fresh run's first act: removes an earlier run's outputs from the
  // folder, its snapshots, restarts and the app's fixed-name files `named`
  // (summary.json, the profile or outline), so that a run stopping before
  // it writes its own never leaves them to pass for its results.
  void clear_earlier_run(const std::vector<std::string>& named, bool quiet) {
    std::size_t removed = series_.clear() + io::remove_files_matching(dir_, restart_file_pattern());
    for (const auto& name : named) {
      std::error_code ec;
      removed += std::filesystem::remove(dir_ / name, ec) ? 1 : 0;
    }
    if (removed > 0 && !quiet)
      std::fprintf(stderr, "%s: removed %zu files of an earlier run from %s\n", app_.c_str(), removed, dir_.c_str());
  }

  // The first snapshot and restart of a fresh run (after clear_earlier_run).
  void begin(const State& y) {
    snapshot(y);
    schedule_.start(y.t);
    restart(y);
  }

  void snapshot(const State& y) {
    auto snap = io::dual_snapshot<Geometry>(y.stress, y.velocity, y.steps, y.t);
    if (add_fields_) add_fields_(y, snap);
    series_.write(snap);
  }

  // add(y, snapshot) adds the app's own fields to every snapshot from now on.
  void add_to_snapshots(std::function<void(const State&, io::Snapshot&)> add) { add_fields_ = std::move(add); }

  void restart(const State& y) const {
    io::RestartData r;
    r.app = app_;
    r.step = y.steps;
    r.time = y.t;
    io::put_particles<Geometry>(r, y.stress, y.velocity);
    io::put_neighbor_list(r, "stress_to_vel", y.stress_to_vel);
    io::put_neighbor_list(r, "vel_to_stress", y.vel_to_stress);
    r.put_scalar("dt_previous", y.dt_last);
    schedule_.put(r);
    put_extra_(r);
    io::write_restart(restart_path(y.steps), r);
  }

  // The last snapshot and restart (nothing is due after them). A step the
  // schedule has just written (a run failing right after an interval
  // output) keeps its snapshot.
  void finish(const State& y) {
    if (series_.last_step() != y.steps) snapshot(y);
    schedule_.finish();
    restart(y);
  }

  OutputSchedule& schedule() { return schedule_; }
  std::filesystem::path restart_path(std::int64_t step) const { return dir_ / restart_file_name(step); }

 private:
  std::string app_;
  std::filesystem::path dir_;
  OutputSchedule schedule_;
  std::function<void(io::RestartData&)> put_extra_;
  std::function<void(const State&, io::Snapshot&)> add_fields_;
  io::SnapshotSeries series_;
};

// The common summary.json fields of a run that reached state y.
template <class ExecSpace, class Geometry, class Mem>
io::RunSummary run_summary(const std::string& app, const ExecSpace& space, const DualHydroState<Geometry, Mem>& y,
                           double wall_seconds) {
  io::RunSummary run;
  run.app = app;
  io::describe_backend(space, run);
  run.geometry = Geometry::name;
  run.n_stress_points = y.stress.size();
  run.n_velocity_points = y.velocity.size();
  run.steps = y.steps;
  run.t_final = y.t;
  run.wall_seconds = wall_seconds;
  return run;
}

// Steps until t_end, max_steps, a failed step, or stop(y) after a step;
// writes the interval outputs on the way. Returns the failure message
// (empty when none); y is then still the last good state.
template <class Stepper, class Geometry, class Mem, class Stop>
std::string run_steps(Stepper& stepper, DualHydroState<Geometry, Mem>& y, double t_end, std::int64_t max_steps,
                      DualRunFiles<Geometry, Mem>& files, io::Progress& progress, Stop&& stop) {
  while (y.t < t_end && y.steps < max_steps) {
    double dt = 0.0;
    try {
      dt = stepper.step(y, t_end);
    } catch (const Error& e) {
      return e.what();
    }
    progress.update(y.steps, y.t, dt);
    // The last step's outputs are the final ones, written after the loop.
    if (stop(y) || y.steps >= max_steps) break;
    if (files.schedule().snapshot_due(y.t, t_end)) files.snapshot(y);
    if (files.schedule().restart_due(y.t, t_end)) files.restart(y);
  }
  return {};
}

}  // namespace hullpoint::app
