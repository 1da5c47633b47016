// Fuzz target: the HDF5 readers (checkpoint with its grains, replay snapshots). The input
// drives what an HDF5 file holds (structure-aware: which of the datasets the
// readers look for are present, their lengths, grid sizes and values, NaN and
// inf included), or, with the first byte odd, what a byte-level corruption
// does to a good checkpoint. Reading it must succeed or end in an InputError
// (or a NumericalError); any other outcome is a bug. One rank.
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "coupling/analytic_samplers.hpp"
#include "coupling/snapshot_file.hpp"
#include "flow/channel_flow.hpp"
#include "flow/flow_output.hpp"
#include "flow/statistics.hpp"
#include "particles/grain_checkpoint.hpp"
#include "particles/particle_recorder.hpp"
#include "particles/particle_system.hpp"

namespace {

// Reads the fuzz input as a stream of small numbers; zeros once it runs out.
class Bytes {
public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t u8() { return at_ < n_ ? d_[at_++] : 0; }
  double value() { // mostly ordinary numbers, sometimes NaN, inf or huge
    const std::uint8_t k = u8();
    if (k == 255) return std::numeric_limits<double>::quiet_NaN();
    if (k == 254) return std::numeric_limits<double>::infinity();
    if (k == 253) return 1e300;
    return (static_cast<double>(k) - 128.0) / 16.0;
  }
  [[nodiscard]] std::size_t left() const { return at_ < n_ ? n_ - at_ : 0; }

private:
  const std::uint8_t* d_;
  std::size_t n_, at_ = 0;
};

const std::string& scratch() {
  static const std::string path = "/tmp/salto_fuzz_" + std::to_string(getpid()) + ".h5";
  return path;
}

// A few grains after a few steps, with what they recorded: the grains' part
// of a checkpoint, to corrupt and read back.
struct Grains {
  salto::LogLawSampler flow{17.5, 0.25};
  salto::ParticleRunSetup setup = [] {
    salto::ParticleRunSetup s;
    s.params.tau_star = 0.0573;
    s.params.forces = salto::ForceSet::from_names({"weight", "drag", "basset"});
    s.lx = 10.0, s.lz = 5.0, s.collisions = true;
    return s;
  }();
  salto::ParticleSystem system{setup, flow, MPI_COMM_SELF};
  salto::ParticleRecorder recorder{salto::RecorderParams{}, setup, MPI_COMM_SELF};
  Grains() { recorder.set_output("/tmp"); } // no trajectories: nothing there is touched
};

salto::GridSpec reader_spec() {
  salto::GridSpec g;
  g.nx = 8, g.ny = 6, g.nz = 4;
  return g;
}

void fill(salto::Field3& f, Bytes& in) {
  for (std::size_t q = 0; q < f.size(); ++q)
    f.data()[q] = in.left() ? in.value() : 0.1 * static_cast<double>(q % 7);
}

std::vector<double> array(Bytes& in, std::size_t expected) {
  const int delta = static_cast<int>(in.u8() % 5) - 2; // length off by -2..2
  const std::size_t n = std::max<long>(0, static_cast<long>(expected) + delta);
  std::vector<double> a(n);
  for (double& x : a)
    x = in.value();
  return a;
}

// A file the readers might meet: the datasets each looks for, each present or
// not, on a grid that may differ from the reader's.
void write_structured(Bytes& in, bool snapshot) {
  salto::GridSpec spec = reader_spec();
  const std::uint8_t shape = in.u8();
  if (shape & 1) spec.nx += 2;
  if (shape & 2) spec.ny += 1;
  const salto::ChannelGrid g(spec, 0, 1);
  const std::uint16_t present = static_cast<std::uint16_t>(in.u8() | (in.u8() << 8));
  auto has = [&](int bit) { return (present >> bit) & 1; };
  salto::H5File f(scratch(), salto::H5File::Mode::Create, MPI_COMM_SELF);
  std::vector<double> dims{double(g.nx), double(g.ny), double(g.nz), g.lx, g.lz};
  if (in.u8() % 4 == 0) dims[in.u8() % 5] = in.value();
  if (has(0)) f.write_array("grid_dims", dims);
  if (has(1)) {
    std::vector<double> y = g.y_face;
    if (in.u8() % 4 == 0 && !y.empty()) y[in.u8() % y.size()] = in.value();
    f.write_array("grid_y_face", y);
  }
  salto::Field3 u(g.nx, g.ny + 1, g.nz_local, 2);
  if (snapshot) {
    const int count = in.u8() % 4;
    std::vector<double> times(count);
    for (int n = 0; n < count; ++n) {
      times[n] = in.value();
      char grp[32];
      std::snprintf(grp, sizeof grp, "s%06d", n);
      for (const char* c : {"/u", "/v", "/w"}) {
        if (!has(2 + (c[1] - 'u'))) continue;
        fill(u, in);
        f.write_field(std::string(grp) + c, u, c[1] == 'v' ? g.ny + 1 : g.ny, g);
      }
      if (has(5)) f.write_scalar(std::string(grp) + "/time", times[n]);
    }
    if (has(6)) f.write_array("times", times.empty() ? array(in, 2) : times);
    return;
  }
  const char* fields[] = {"u", "v", "w", "p"};
  for (int q = 0; q < 4; ++q) {
    if (!has(2 + q)) continue;
    fill(u, in);
    f.write_field(fields[q], u, q == 1 ? g.ny + 1 : g.ny, g);
  }
  const char* scalars[] = {"time", "step", "dpdx_drive"};
  for (int q = 0; q < 3; ++q)
    if (has(6 + q)) f.write_scalar(scalars[q], in.value());
  if (has(9)) f.write_array("stats_sums", array(in, 9 * static_cast<std::size_t>(spec.ny)));
  if (has(10)) f.write_array("stats_meta", array(in, 5));
}

// A good checkpoint, then bytes overwritten or the file cut short.
void write_corrupted(Bytes& in) {
  {
    const salto::ChannelGrid g(reader_spec(), 0, 1);
    salto::ChannelFlow flow(g, salto::FlowParams{}, MPI_COMM_SELF);
    salto::FlowStatistics stats(g);
    Grains grains;
    grains.system.seed_particles(6, 2.0);
    for (int n = 0; n < 4; ++n) {
      grains.system.step();
      grains.recorder.after_step(grains.system);
    }
    salto::write_checkpoint(scratch(), flow, stats, [&](salto::H5File& f) {
      salto::GrainCheckpoint::write(grains.system, f, "grains/0/system");
      grains.recorder.write_state(f, "grains/0/record");
    });
  }
  std::fstream file(scratch(), std::ios::in | std::ios::out | std::ios::binary);
  file.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(file.tellg());
  const std::uint8_t edits = in.u8() % 16;
  for (int e = 0; e < edits && in.left() >= 3; ++e) {
    const std::size_t at = (static_cast<std::size_t>(in.u8()) << 8 | in.u8()) * 7 % size;
    file.seekp(static_cast<std::streamoff>(at));
    const char b = static_cast<char>(in.u8());
    file.write(&b, 1);
  }
  file.close();
  if (in.u8() % 4 == 0) std::filesystem::resize_file(scratch(), size * in.u8() / 256);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  MPI_Init(argc, argv); // finalized at exit by Open MPI's own handler
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::uint8_t mode = in.u8();
  const bool corrupt = mode & 1, snapshot = (mode & 2) && !corrupt;
  try {
    if (corrupt)
      write_corrupted(in);
    else
      write_structured(in, snapshot);
  } catch (const std::exception&) {
    return 0; // the writer refused (an invalid layout): nothing to read
  }
  const salto::ChannelGrid g(reader_spec(), 0, 1);
  try {
    if (snapshot) {
      const std::vector<double> times = salto::snapshot_times(scratch(), g, MPI_COMM_SELF);
      salto::FlowState s(g);
      for (std::size_t n = 0; n < times.size(); ++n)
        salto::read_snapshot(scratch(), static_cast<int>(n), g, salto::WallCondition::NoSlip,
                             salto::WallCondition::NoSlip, MPI_COMM_SELF, s);
    } else {
      salto::ChannelFlow flow(g, salto::FlowParams{}, MPI_COMM_SELF);
      salto::FlowStatistics stats(g);
      salto::read_checkpoint(scratch(), flow, stats);
      salto::H5File f(scratch(), salto::H5File::Mode::Read, MPI_COMM_SELF);
      if (f.has("grains")) {
        Grains grains;
        salto::GrainCheckpoint::read(grains.system, f, "grains/0/system");
        grains.recorder.read_state(f, "grains/0/record");
      }
    }
  } catch (const salto::InputError&) {
  } catch (const salto::NumericalError&) {
  }
  std::remove(scratch().c_str());
  return 0;
}
