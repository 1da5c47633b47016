#pragma once
// The two time levels of the LES that the grains interpolate between, in the
// layout they read: per node, each value's two levels side by side, so one
// trilinear read serves both levels (and u, v, w of a node, or its six derived
// fields, share cache lines). The levels take turns in the two slots: a new
// level overwrites the older one in place, nothing is shifted. Per node
// (i, j, k): u on its x face, v on its y face, w on its z face (the staggered
// fields' own indices), and at the centre of cell (i, j, k) the vorticity
// (wx, wy, wz) and the convective acceleration (u . grad) u (cx, cy, cz).
// Channel units. With a single-precision copy, the rows written are also
// held as floats (half the bytes a grain's reads bring in).
#include <mpi.h>

#include <algorithm>

#include "core/grid.hpp"
#include "core/node_records.hpp"
#include "coupling/flow_snapshot.hpp"
#include "flow/flow_state.hpp"
#include "particles/flow_sampler.hpp"

namespace salto {

class FlowLevels {
public:
  FlowLevels(const ChannelGrid& g, const SampleNeeds& needs, bool single_copy = false);
  static constexpr int kVelocityGhosts = FlowSnapshot::kVelocityGhosts;
  // value q (0..2) of both slots: u0 u1 v0 v1 w0 w1.
  static constexpr int kVelocityValues = 6;
  // value q (0..5: wx wy wz cx cy cz) of both slots at 2q, 2q + 1.
  static constexpr int kDerivedValues = 12;

  // The flow (live LES) or a stored snapshot (replay) becomes the later
  // level; the former later level becomes the earlier one. Live, only the
  // rows up to channel height `top` (h) are written: the grains keep to the
  // bottom of the channel, and the rest of it would cost the flow step a
  // pass over memory it does not need (sampling above is refused).
  void push(const FlowState& s, MPI_Comm comm, double top = 2.0) {
    push_fields(s.u, s.v, s.w, s.time, comm, top);
  }
  void push(const FlowSnapshot& s, MPI_Comm comm) { push_fields(s.u, s.v, s.w, s.time, comm, 2.0); }
  // Both levels the same instant (grains released at one time).
  template <class Level> void hold(const Level& s, MPI_Comm comm) {
    push(s, comm);
    single_ = true;
  }
  // Makes (earlier, later) the levels, pushing only what is not held already
  // (a replay reaches its snapshots in order, and loops).
  void set(const FlowSnapshot& earlier, const FlowSnapshot& later, MPI_Comm comm);

  [[nodiscard]] double earlier_time() const { return time_[earlier_slot()]; }
  [[nodiscard]] double later_time() const { return time_[later_]; }
  [[nodiscard]] int earlier_slot() const { return single_ ? later_ : 1 - later_; }
  [[nodiscard]] int later_slot() const { return later_; }
  [[nodiscard]] const NodeRecords<kVelocityValues>& velocity() const { return velocity_; }
  [[nodiscard]] const NodeRecords<kDerivedValues>& derived() const { return derived_; }
  // The same as floats (empty unless asked for).
  [[nodiscard]] bool has_single_copy() const { return !velocity_single_.empty(); }
  [[nodiscard]] const NodeRecords<kVelocityValues, float>& velocity_single() const {
    return velocity_single_;
  }
  [[nodiscard]] const NodeRecords<kDerivedValues, float>& derived_single() const {
    return derived_single_;
  }
  // The highest stencil row (a centre or face row j, read with j + 1) that
  // both levels hold.
  [[nodiscard]] int top_row() const {
    return single_ ? top_row_[later_] : std::min(top_row_[0], top_row_[1]);
  }

  // Bytes on this rank with every derived field (an upper bound).
  [[nodiscard]] static double bytes(const ChannelGrid& g) {
    return (kVelocityValues + kDerivedValues) * 8.0 * (g.nx + 2.0) * (g.ny + 2.0) *
           (g.nz_local + 2.0 * kVelocityGhosts);
  }

private:
  void push_fields(const Field3& u, const Field3& v, const Field3& w, double time, MPI_Comm comm,
                   double top);
  // The velocity fields (x and y ghosts, the slab's planes, rows -1..rows)
  // into slot `slot`.
  void write_velocity(const Field3& u, const Field3& v, const Field3& w, int slot, int rows,
                      MPI_Comm comm);
  // The derived fields of slot `slot` on rows 0..rows-2 (all rows and both
  // wall ghosts when rows reaches ny).
  void compute_derived(int slot, int rows, MPI_Comm comm);
  // Slot `slot` of rows -1..rows (every plane, ghosts included) into the floats.
  void copy_single(int slot, int rows);
  // The derived records' wall ghost rows (extrapolated) and x ghosts (periodic)
  // of rows -1..last (all rows with all_rows).
  void fill_derived_ghosts(int slot, int last, bool all_rows);

  const ChannelGrid& g_;
  SampleNeeds needs_;
  NodeRecords<kVelocityValues> velocity_;
  NodeRecords<kDerivedValues> derived_; // empty unless vorticity or dudt is needed
  NodeRecords<kVelocityValues, float> velocity_single_;
  NodeRecords<kDerivedValues, float> derived_single_;
  double time_[2] = {0.0, 0.0};
  int top_row_[2] = {0, 0};
  int later_ = 0;
  bool single_ = true; // both levels the one in the later slot
  bool empty_ = true;  // nothing pushed yet
};

} // namespace salto
