#pragma once
// The grains' part of a checkpoint: a ParticleSystem's whole state under one
// HDF5 group, so a stopped run continues as if it had not stopped. Every grain
// column is one dataset (rows in rank order, each rank's grains in their
// memory order), readable with h5py: every grain with its jump in progress,
// Basset history and draw counts (the counter-based streams need nothing
// else), the jumps so far, the counters, the audit and the clock.
#include <cstddef>
#include <string>
#include <vector>

namespace salto {

class H5File;
class ParticleSystem;

class GrainCheckpoint {
public:
  // Collective.
  static void write(const ParticleSystem& grains, H5File& file, const std::string& at);
  // Collective. Read back on as many ranks as wrote it, each rank takes its
  // own grains in their order, so the run continues bit for bit; on another
  // rank count each takes the grains of its slab. Throws InputError for a
  // record that does not fit the setup.
  static void read(ParticleSystem& grains, H5File& file, const std::string& at);

private:
  // The rows of the grain columns under g this rank takes.
  static std::vector<std::size_t> rows_to_read(const ParticleSystem& grains, H5File& file,
                                               const std::string& g, std::size_t total);
  static void read_basset(ParticleSystem& grains, H5File& file, const std::string& g,
                          const std::vector<std::size_t>& rows, std::size_t total);
  // InputError when a grain read lies below the bed or above the flow's top
  // (collective).
  static void refuse_grains_outside(const ParticleSystem& grains, const std::string& g);
  // The clock, counters, audit and jumps so far.
  static void read_clock_and_tallies(ParticleSystem& grains, H5File& file, const std::string& at);
};

} // namespace salto
