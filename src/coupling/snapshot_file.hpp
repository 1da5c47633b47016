#pragma once
// Velocity snapshots of an LES run for later replay (the thesis's method):
// snapshots.h5 holds the grid's y faces and, per snapshot n, the groups
// sNNNNNN/{u,v,w,time}; "count" and "times" index them; "roughness_height"
// is the LES's roughness layer (the grains' crests in a replay). The file is opened
// and closed for every snapshot, so it is readable after a crash.
#include <mpi.h>

#include <string>
#include <vector>

#include "core/grid.hpp"
#include "flow/flow_state.hpp"

namespace salto {

// InputError unless `path` holds the `keep` snapshots a continued run appends
// to; reads only (collective).
void check_snapshots_to_continue(const std::string& path, long long keep, MPI_Comm comm);

class SnapshotWriter {
public:
  SnapshotWriter(std::string path, const ChannelGrid& g, MPI_Comm comm,
                 double roughness_height = 0.0);
  // Continues the file of a run stopped when it held `keep` snapshots: later
  // ones (written after its checkpoint) are dropped. InputError if it holds fewer.
  SnapshotWriter(std::string path, const ChannelGrid& g, MPI_Comm comm, long long keep);
  void write(const FlowState& s);
  [[nodiscard]] int count() const { return static_cast<int>(times_.size()); }

private:
  std::string path_;
  const ChannelGrid& g_;
  MPI_Comm comm_;
  std::vector<double> times_;
};

// Times of the stored snapshots; throws InputError when the file does not
// match the grid, or (files that record it) the case's roughness height.
std::vector<double> snapshot_times(const std::string& path, const ChannelGrid& g, MPI_Comm comm,
                                   double roughness_height = 0.0);
// Reads snapshot n into the state's velocity (interior), then sets the wall
// ghosts and halos.
void read_snapshot(const std::string& path, int n, const ChannelGrid& g, WallCondition bottom,
                   WallCondition top, MPI_Comm comm, FlowState& s);

} // namespace salto
