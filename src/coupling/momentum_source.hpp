#pragma once
// Two-way coupling: the impulse each grain received from the fluid is given
// back to the fluid with the opposite sign, so the fluid and grain momenta
// balance. In x and z it goes to the staggered velocity nodes with the
// bilinear weights that interpolation uses; in y the linear weights are
// averaged over the grain's height, so a grain taller than the wall-normal
// cells (sand at the bed of a wall-resolved LES: d+ about 20 against a first
// cell of dy+ = 1) spreads its impulse over the rows it spans instead of
// concentrating it in one thin row, where the fluid it moves would be far
// less than the grain's own volume and its kick would come back to the grain
// as a spurious fluid acceleration (docs/numerics.md). The increments are added to the velocity
// after the grains' sub-steps and the field is projected again.
#include <mpi.h>

#include <utility>
#include <vector>

#include "coupling/staggered_interpolation.hpp"
#include "flow/channel_flow.hpp"

namespace salto {

class MomentumSource {
public:
  // crest_height: channel y of the bed crests (see SnapshotSampler).
  MomentumSource(const ChannelGrid& g, double d_over_h, MPI_Comm comm, double crest_height = 0.0);
  // x: grain position, impulse: per unit grain volume, both in grain units.
  void deposit(const Vec3& x, const Vec3& impulse);
  // Adds the deposited momentum to the flow (then projects) and clears it.
  // Returns the momentum added, summed over ranks (channel units).
  Vec3 apply(ChannelFlow& flow);

private:
  void fold_ghosts(Field3& f, bool face_in_y);
  const ChannelGrid& g_;
  // The wall-normal nodes: cell centres j = -1..ny (u, w), faces j = 0..ny (v).
  std::vector<double> y_centres_, y_faces_;
  StaggeredInterpolator interp_;
  double scale_, grain_volume_, crest_;
  MPI_Comm comm_;
  // A grain a little outside the slab still deposits on its cell's corners.
  static constexpr int kGhosts = 2;
  Field3 mx_, my_, mz_; // momentum per velocity node
};

// The weight of each node of `nodes` (ascending positions) in linear
// interpolation, averaged over [lo, hi] (a point when lo == hi), as (index,
// weight) pairs; outside the nodes the end node's weight is 1. They sum to one.
std::vector<std::pair<int, double>> averaged_linear_weights(const std::vector<double>& nodes,
                                                            double lo, double hi);

// Fluid momentum, sum over the velocity nodes of u dV (channel units), all ranks.
Vec3 fluid_momentum(const ChannelFlow& flow);

} // namespace salto
