#pragma once
// When a run stops, how its last step lands on the end time, and when a
// periodic output is due: one rule for the flow, replay and grain-only loops.
#include <algorithm>
#include <cmath>

namespace salto {

class RunClock {
public:
  RunClock(double end_time, long long max_steps) : end_(end_time), max_steps_(max_steps) {}
  // A run of fixed steps dt from t = 0 takes round(end_time / dt) of them
  // (capped at max_steps), counted rather than summed so long runs do not
  // drift by a step.
  static RunClock fixed_steps(double end_time, double dt, long long max_steps) {
    return {end_time, std::min(max_steps, static_cast<long long>(std::llround(end_time / dt)))};
  }

  [[nodiscard]] double end_time() const { return end_; }
  [[nodiscard]] long long max_steps() const { return max_steps_; }
  [[nodiscard]] bool has_end_time() const { return end_ < 1e29; }

  // Another step is due while the end time is not reached (to round-off) and
  // the step cap not hit.
  [[nodiscard]] bool running(double t, long long steps_done) const {
    return steps_done < max_steps_ && t < end_ * (1.0 - 1e-12);
  }
  // The step to take instead of dt so the run lands exactly on the end time.
  [[nodiscard]] double landing_step(double t, double dt) const {
    return has_end_time() ? std::min(dt, end_ - t) : dt;
  }
  // Fixed steps (the grains): another step of dt fits before `until` (the end
  // time unless given) when it passes it by no more than round-off.
  [[nodiscard]] bool fits(double t, double dt, long long steps_done) const {
    return fits_before(t, dt, end_) && steps_done < max_steps_;
  }
  [[nodiscard]] static bool fits_before(double t, double dt, double until) {
    return t + dt <= until + 1e-9 * dt;
  }
  // A periodic output every `every` steps (0: never) is due at `step`.
  [[nodiscard]] static bool due(long long step, long long every) {
    return every > 0 && step % every == 0;
  }

private:
  double end_;
  long long max_steps_;
};

} // namespace salto
