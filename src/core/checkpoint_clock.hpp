#pragma once
// What a run loop asks between its steps: has a rank been signalled to stop
// (stop_request.hpp), and is a checkpoint due by the wall clock
// (run.checkpoint_wall_interval: a batch job killed at its time limit loses
// at most that much). The root keeps the clock, so every rank checkpoints at
// the same step; one small collective a step.
#include <chrono>

#include "core/mpi_comm.hpp"

namespace salto {

class CheckpointClock {
public:
  explicit CheckpointClock(double wall_interval_s) : interval_s_(wall_interval_s) {}
  struct Between {
    int stop = 0;            // the signal (0: none)
    bool checkpoint = false; // the wall interval has passed since the last one
  };
  [[nodiscard]] Between poll(const Comm& comm) const;
  void written() { last_ = std::chrono::steady_clock::now(); }

private:
  double interval_s_; // 0: no wall-clock checkpoints
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

} // namespace salto
