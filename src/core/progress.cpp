#include "core/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace salto {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[64];
  const long long t = static_cast<long long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

ProgressReporter::ProgressReporter(bool enabled, double interval_s, long long max_steps,
                                   double end_time)
    : enabled_(enabled), interval_s_(interval_s), max_steps_(max_steps), end_time_(end_time),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressReporter::update(long long step, double time, double dt, double cfl, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (first_step_ < 0) {
    first_step_ = step;
    first_time_ = time;
  }
  if (!force && std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  // Fraction done by whichever limit comes first.
  double left = INFINITY;
  if (max_steps_ > 0 && step > first_step_)
    left = std::min(left, wall * double(max_steps_ - step) / double(step - first_step_));
  if (end_time_ < 1e29 && time > first_time_)
    left = std::min(left, wall * (end_time_ - time) / (time - first_time_));
  std::fprintf(stderr, "step %8lld  t %10.4f  dt %9.3e  CFL %5.3f  wall %9s  ETA %9s\n", step, time,
               dt, cfl, format_duration(wall).c_str(), format_duration(left).c_str());
}

} // namespace salto
