#pragma once
// Grains between MPI ranks: each grain lives on the rank whose z-slab holds
// it, moves to its new owner after every step (with its history integral),
// and the collision search of a rank sees copies of the neighbours' grains
// near its slab faces. The slabs match the flow's decomposition when the
// grains live in a channel, or split the bed footprint evenly.
#include <mpi.h>

#include <utility>
#include <vector>

#include "particles/basset_history.hpp"
#include "particles/particle_store.hpp"

namespace salto {

class GrainExchange {
public:
  // lz: periodic span of the footprint in z (d); slab_bounds: the ranks' slab
  // edges (nranks + 1 values, d), or empty for equal slabs.
  GrainExchange(double lz, std::vector<double> slab_bounds, MPI_Comm comm);

  [[nodiscard]] int owner_of(double z) const;
  [[nodiscard]] bool owns(double z) const { return owner_of(z) == rank_; }
  [[nodiscard]] int ranks() const { return nranks_; }
  // How far (d, periodic) z lies outside this rank's slab: 0 inside. A grain
  // has moved so far since the last migration.
  [[nodiscard]] double outside_slab(double z) const;

  // Whether a grain at z is within `band` of this slab's faces (or outside
  // it): the grains band_copies sends.
  [[nodiscard]] bool near_faces(double z, double band) const;

  // Sends the grains that left this slab to their owners and takes in theirs.
  void migrate(ParticleStore& store, BassetHistory& basset) const;

  // Records of `width` doubles (z at index 2, the grain id at index width - 1)
  // of the other ranks' grains within `band` of this slab's faces; each grain
  // once. Empty on one rank.
  [[nodiscard]] std::vector<double> band_copies(const std::vector<double>& own_records,
                                                std::size_t width, double band) const;

private:
  // This rank's slab [z_lo, z_hi), d.
  [[nodiscard]] std::pair<double, double> slab_edges() const;
  double lz_;
  std::vector<double> bounds_;
  MPI_Comm comm_;
  int rank_ = 0, nranks_ = 1;
};

} // namespace salto
