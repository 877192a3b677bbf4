#include <hullpoint/io/progress.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>

namespace hullpoint::io {

namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string duration_text(double s) {
  char buf[64];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

}  // namespace

Progress::Progress(double t_start, double t_end, bool quiet)
    : Progress(t_start, t_end, quiet, std::cerr, steady_seconds) {}

Progress::Progress(double t_start, double t_end, bool quiet, std::ostream& out, Clock clock, double interval_seconds)
    : t_start_(t_start),
      t_end_(t_end),
      quiet_(quiet),
      out_(&out),
      clock_(std::move(clock)),
      interval_(interval_seconds),
      wall_start_(clock_()),
      last_print_(wall_start_) {}

double Progress::estimate_left(double t) const {
  const double done = t - t_start_;
  if (!(done > 0)) return -1.0;
  const double elapsed = clock_() - wall_start_;
  const double left = t_end_ - t;
  return left > 0 ? elapsed * left / done : 0.0;
}

bool Progress::update(std::int64_t step, double t, double dt) {
  if (quiet_) return false;
  const double now = clock_();
  if (now - last_print_ < interval_) return false;
  last_print_ = now;
  printed_ = true;
  char buf[160];
  std::snprintf(buf, sizeof buf, "step %lld  t = %.6g us  dt = %.3g us", static_cast<long long>(step), t, dt);
  *out_ << buf;
  const double left = estimate_left(t);
  if (left >= 0) *out_ << "  ~ " << duration_text(left) << " left";
  *out_ << '\n' << std::flush;
  return true;
}

void Progress::finish(std::int64_t step, double t) {
  if (quiet_) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "done: %lld steps, t = %.6g us, ", static_cast<long long>(step), t);
  *out_ << buf << duration_text(clock_() - wall_start_) << " wall\n" << std::flush;
}

}  // namespace hullpoint::io
