#pragma once
// A progress line on stderr for long runs: step, t, dt and the estimated
// wall time left, at most once per interval (1 s), nothing when quiet.

#include <cstdint>
#include <functional>
#include <iosfwd>

namespace hullpoint::io {

class Progress {
 public:
  // Seconds since some fixed origin; tests pass a fake clock.
  using Clock = std::function<double()>;

  // t_start..t_end: the simulated interval the estimate extrapolates over.
  Progress(double t_start, double t_end, bool quiet = false);
  Progress(double t_start, double t_end, bool quiet, std::ostream& out, Clock clock, double interval_seconds = 1.0);

  // Prints "step 120  t = 12.5 us  dt = 0.031 us  ~ 40 s left" when at least
  // the interval has passed since the last line; returns whether it printed.
  bool update(std::int64_t step, double t, double dt);
  // The closing line (always, unless quiet): steps, t and the wall time.
  void finish(std::int64_t step, double t);

  // Wall seconds left, extrapolated linearly in simulated time; < 0 when
  // there is nothing to extrapolate from yet.
  double estimate_left(double t) const;

 private:
  double t_start_, t_end_;
  bool quiet_;
  std::ostream* out_;
  Clock clock_;
  double interval_;
  double wall_start_;
  double last_print_;
  bool printed_ = false;
};

}  // namespace hullpoint::io
