#pragma once
// The bed's roughness in the LES: a parametric drag in the layer of the bed
// grains, after the parametric forcing of Busse & Sandham (2012, J. Fluid
// Mech. 712):
//   f_i = -alpha F(y) |u_i| u_i,
// F the fraction of a node's control volume below the crest height h_r above
// either wall (both walls, so the channel stays symmetric and its statistics
// fold). alpha (1/h) sets the roughness function Delta U+ the mean profile
// shows; the grains' crests sit at y = h_r. Explicit in the RK3 step, like
// convection. Channel units.
#include <mpi.h>

#include "core/grid.hpp"
#include "flow/flow_state.hpp"
#include "flow/momentum_terms.hpp"

namespace salto {

struct RoughnessParams {
  double height = 0.0; // h_r: crest height above each wall (h)
  double alpha = 0.0;  // drag factor (1/h)
  [[nodiscard]] bool active() const { return height > 0.0 && alpha > 0.0; }
};

class RoughnessForcing {
public:
  RoughnessForcing(const ChannelGrid& g, RoughnessParams params);
  // rhs += f on the velocity nodes of the roughness layers.
  void add(const FlowState& s, MomentumRhs& rhs) const;
  void add_row(const FlowState& s, int j, int k, MomentumRhs& rhs) const; // row (j, k) only
  // Largest drag rate alpha F |u_i| (1/time) on this rank, for the step limit.
  [[nodiscard]] double max_rate(const FlowState& s) const;
  // The mean drag the layers take from the flow per unit wall area, both
  // walls together (h u_tau^2 units: the drive balances it with the wall shear).
  [[nodiscard]] double wall_parallel_drag(const FlowState& s, MPI_Comm comm) const;
  // F at the cell centres (u, w) of row j and at the v face j.
  [[nodiscard]] double centre_fraction(int j) const { return f_centre_[j]; }
  [[nodiscard]] double face_fraction(int j) const { return f_face_[j]; }

private:
  const ChannelGrid& g_;
  RoughnessParams params_;
  std::vector<double> f_centre_, f_face_; // F per row
};

} // namespace salto
