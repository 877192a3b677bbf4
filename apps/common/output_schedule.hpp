#pragma once
// When a run writes its interval outputs: a snapshot and a restart file
// every so many microseconds of simulated time (0: none between the first
// and the last). A step that crosses several intervals writes once. The
// next times are part of the restart, so a restarted run writes at the
// same steps as the original.

#include <hullpoint/io/restart.hpp>

namespace hullpoint::app {

class OutputSchedule {
 public:
  OutputSchedule(double snapshot_interval, double restart_interval)
      : snapshot_interval_(snapshot_interval), restart_interval_(restart_interval) {}

  // The first outputs were written at t.
  void start(double t) {
    next_snapshot_ = after(t, snapshot_interval_);
    next_restart_ = after(t, restart_interval_);
  }
  // Whether a snapshot is due after a step to t (< t_end: the final one is
  // written anyway); moves the next time past t when it is.
  bool snapshot_due(double t, double t_end) { return due(t, t_end, snapshot_interval_, next_snapshot_); }
  bool restart_due(double t, double t_end) { return due(t, t_end, restart_interval_, next_restart_); }
  // After the final outputs nothing is due any more.
  void finish() { next_snapshot_ = next_restart_ = -1.0; }

  void put(io::RestartData& r) const {
    r.put_scalar("next_snapshot", next_snapshot_);
    r.put_scalar("next_restart", next_restart_);
  }
  void get(const io::RestartData& r) {
    next_snapshot_ = r.scalar("next_snapshot");
    next_restart_ = r.scalar("next_restart");
  }

 private:
  static double after(double t, double interval) { return interval > 0.0 ? t + interval : -1.0; }
  static bool due(double t, double t_end, double interval, double& next) {
    if (!(next > 0.0 && t >= next && t < t_end)) return false;
    while (next <= t) next += interval;
    return true;
  }

  double snapshot_interval_, restart_interval_;
  double next_snapshot_ = -1.0, next_restart_ = -1.0;
};

}  // namespace hullpoint::app
