#pragma once
// A progress line on stderr at most every `interval_s` seconds of wall time:
// step, simulated time, dt, CFL, wall time and the estimated time left.
#include <chrono>
#include <string>

namespace salto {

class ProgressReporter {
public:
  ProgressReporter(bool enabled, double interval_s, long long max_steps, double end_time);
  void update(long long step, double time, double dt, double cfl, bool force = false);

private:
  bool enabled_;
  double interval_s_;
  long long max_steps_;
  double end_time_;
  long long first_step_ = -1;
  double first_time_ = 0.0;
  std::chrono::steady_clock::time_point start_, last_;
};

std::string format_duration(double seconds);

} // namespace salto
