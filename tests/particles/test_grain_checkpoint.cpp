// The grains' part of a checkpoint: a system written after some steps and
// read into a fresh one continues bit for bit (positions, velocities, spins,
// jumps, counters), with collisions and the Basset history (both methods), on
// every rank count the suite runs; a record of another setup is refused; the
// dispersion sums and the text datasets come back as they were.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "core/mpi_comm.hpp"
#include "coupling/analytic_samplers.hpp"
#include "particles/dispersion.hpp"
#include "particles/grain_checkpoint.hpp"
#include "particles/particle_system.hpp"

using namespace salto;

namespace {

std::string scratch(const char* what) {
  // The root's pid names the file, so every rank opens the same one.
  int pid = static_cast<int>(getpid());
  MPI_Bcast(&pid, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return "/tmp/salto_grain_checkpoint_" + std::string(what) + std::to_string(pid) + ".h5";
}

ParticleRunSetup colliding_grains(BassetMethod method) {
  ParticleRunSetup s;
  s.params.tau_star = 0.0573;
  s.params.forces = ForceSet::from_names({"weight", "drag", "lift", "basset"});
  s.basset_method = method;
  s.lx = 20.0;
  s.lz = 10.0;
  s.collisions = true;
  s.dt = 0.02;
  s.audit_interval = 10;
  return s;
}

void expect_same(const ParticleSystem& a, const ParticleSystem& b) {
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
  const auto sa = a.gather_states(~std::uint64_t{0}), sb = b.gather_states(~std::uint64_t{0});
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t q = 0; q < sa.size(); ++q)
    ASSERT_EQ(sa[q], sb[q]) << "grain row " << q;
  const auto ja = a.gather_jumps(), jb = b.gather_jumps();
  ASSERT_EQ(ja.size(), jb.size());
  for (std::size_t q = 0; q < ja.size(); ++q) {
    EXPECT_EQ(ja[q].id, jb[q].id);
    EXPECT_EQ(ja[q].length, jb[q].length);
    EXPECT_EQ(ja[q].height, jb[q].height);
  }
  const auto ca = a.counters(), cb = b.counters();
  EXPECT_EQ(ca.bed_impacts, cb.bed_impacts);
  EXPECT_EQ(ca.particle_collisions, cb.particle_collisions);
  EXPECT_EQ(ca.rest_events, cb.rest_events);
  EXPECT_EQ(a.audit().checks, b.audit().checks);
  EXPECT_EQ(a.audit().max_overlap, b.audit().max_overlap);
}

} // namespace

TEST(GrainCheckpoint, ContinuesBitForBit) {
  const LogLawSampler flow(17.5, 0.25);
  for (const BassetMethod method : {BassetMethod::WindowTail, BassetMethod::Full}) {
    const ParticleRunSetup s = colliding_grains(method);
    ParticleSystem whole(s, flow, MPI_COMM_WORLD);
    whole.seed_particles(200, 3.0);
    for (int n = 0; n < 60; ++n)
      whole.step();
    const std::string path = scratch("whole");
    write_hdf5_atomically(path, MPI_COMM_WORLD,
                          [&](H5File& f) { GrainCheckpoint::write(whole, f, "grains/0/system"); });
    ParticleSystem continued(s, flow, MPI_COMM_WORLD);
    {
      H5File f(path, H5File::Mode::Read, MPI_COMM_WORLD);
      GrainCheckpoint::read(continued, f, "grains/0/system");
    }
    expect_same(whole, continued);
    for (int n = 0; n < 60; ++n) {
      whole.step();
      continued.step();
    }
    expect_same(whole, continued);
    EXPECT_GT(whole.counters().particle_collisions, 0) << "no collisions: the test saw none";
    const std::size_t jumps = whole.gather_jumps().size(); // on the root
    if (Comm().is_root()) {
      EXPECT_GT(jumps, 0u) << "no jumps: the test saw none";
    }
    Comm().barrier();
    if (Comm().is_root()) std::remove(path.c_str());
  }
}

TEST(GrainCheckpoint, RecordOfAnotherSetupIsRefused) {
  const LogLawSampler flow(17.5, 0.25);
  ParticleRunSetup s = colliding_grains(BassetMethod::WindowTail);
  ParticleSystem written(s, flow, MPI_COMM_WORLD);
  written.seed_particles(50, 3.0);
  written.step();
  const std::string path = scratch("other");
  write_hdf5_atomically(path, MPI_COMM_WORLD,
                        [&](H5File& f) { GrainCheckpoint::write(written, f, "grains/0/system"); });
  s.params.basset_window = 8; // another history length per grain
  ParticleSystem other(s, flow, MPI_COMM_WORLD);
  H5File f(path, H5File::Mode::Read, MPI_COMM_WORLD);
  EXPECT_THROW(GrainCheckpoint::read(other, f, "grains/0/system"), InputError);
  EXPECT_THROW(GrainCheckpoint::read(other, f, "grains/1/system"), InputError);
  Comm().barrier();
  if (Comm().is_root()) std::remove(path.c_str());
}

TEST(GrainCheckpoint, DispersionSumsComeBack) {
  DispersionStats a(0.1, 5, 40), b(0.1, 5, 40);
  std::vector<std::uint64_t> ids = {0, 1, 2};
  std::vector<double> x = {0.0, 1.0, 2.0}, z = {0.0, 0.5, 1.0};
  auto move = [&](int n) {
    for (std::size_t p = 0; p < x.size(); ++p) {
      x[p] += 0.3 + 0.01 * static_cast<double>(p * n % 7);
      z[p] += 0.02 * static_cast<double>((p + n) % 3) - 0.02;
    }
  };
  for (int n = 0; n < 23; ++n, move(n))
    a.sample(ids, x, z);
  b.set_raw(a.raw());
  for (int n = 23; n < 60; ++n, move(n)) {
    a.sample(ids, x, z);
    b.sample(ids, x, z);
  }
  const auto ca = a.curve(), cb = b.curve();
  EXPECT_EQ(ca.lag, cb.lag);
  EXPECT_EQ(ca.var_x, cb.var_x);
  EXPECT_EQ(ca.var_z, cb.var_z);
  std::vector<double> cut = a.raw();
  cut.pop_back();
  EXPECT_THROW(b.set_raw(cut), InputError);
  DispersionStats other_lag(0.1, 5, 30);
  EXPECT_THROW(other_lag.set_raw(a.raw()), InputError);
}

TEST(GrainCheckpoint, TextAndRootArraysComeBack) {
  const std::string path = scratch("text");
  const std::string text = "[case]\nname = \"ñandú\" # any byte\n";
  {
    H5File f(path, H5File::Mode::Create, MPI_COMM_WORLD);
    f.write_text("run/case", Comm().is_root() ? text : "ignored elsewhere");
    f.write_root_array(
        "rows", Comm().is_root() ? std::vector<double>{1, 2, 3, 4, 5, 6} : std::vector<double>{},
        2);
    f.write_root_array("none", {});
  }
  H5File f(path, H5File::Mode::Read, MPI_COMM_WORLD);
  EXPECT_EQ(f.read_text("run/case"), text);
  EXPECT_EQ(f.read_array("rows"), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_TRUE(f.read_array("none").empty());
  EXPECT_THROW((void)f.read_text("rows/not_there"), InputError);
  Comm().barrier();
  if (Comm().is_root()) std::remove(path.c_str());
}
