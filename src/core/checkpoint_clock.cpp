#include "core/checkpoint_clock.hpp"

#include "core/stop_request.hpp"

namespace salto {

CheckpointClock::Between CheckpointClock::poll(const Comm& comm) const {
  const double since =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
  int flags[2] = {stop_signal_here(), comm.is_root() && interval_s_ > 0 && since >= interval_s_};
  MPI_Allreduce(MPI_IN_PLACE, flags, 2, MPI_INT, MPI_MAX, comm.get());
  return {flags[0], flags[1] != 0};
}

} // namespace salto
