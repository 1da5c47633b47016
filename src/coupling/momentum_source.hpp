#pragma once
// Two-way coupling: the impulse each grain received from the fluid is given
// back to the fluid with the opposite sign, spread over the staggered velocity
// nodes with the trilinear weights that interpolation uses, so the fluid and
// grain momenta balance. The increments are added to the velocity after the
// grains' sub-steps and the field is projected again.
#include <mpi.h>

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
  StaggeredInterpolator interp_;
  double scale_, grain_volume_, crest_;
  MPI_Comm comm_;
  // A grain a little outside the slab still deposits on its cell's corners.
  static constexpr int kGhosts = 2;
  Field3 mx_, my_, mz_; // momentum per velocity node
};

// Fluid momentum, sum over the velocity nodes of u dV (channel units), all ranks.
Vec3 fluid_momentum(const ChannelFlow& flow);

} // namespace salto
