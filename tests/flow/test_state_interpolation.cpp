// A checkpoint carried onto another grid (flow.init.type = "state"): exact on
// the same grid, second order on a smooth field, refused for another box; a
// state that is not finite is neither written as a checkpoint nor read.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"
#include "flow/flow_output.hpp"
#include "flow/initial_condition.hpp"
#include "flow/projection.hpp"
#include "flow/state_interpolation.hpp"
#include "flow/statistics.hpp"
#include "flow_test_utils.hpp"
#include "order_check.hpp"

using namespace salto;
using salto::test::At;

namespace {

std::string checkpoint_path(const std::string& tag) {
  // One name per rank count: the 1- and 2-rank suites may run at once.
  return (std::filesystem::temp_directory_path() /
          ("salto_state_" + tag + "_np" + std::to_string(Comm().size()) + ".h5"))
      .string();
}

GridSpec spec(int nx, int ny, int nz, double stretching) {
  return test::channel_spec(nx, ny, nz, 2.0 * M_PI, M_PI, stretching);
}

FlowParams no_sgs() {
  FlowParams p;
  p.re_tau = 180.0;
  p.sgs = false;
  return p;
}

// A smooth divergence-free field that vanishes at both walls: u(y, z), v = 0, w(x, y).
double u_exact(double, double y, double z) {
  return std::sin(0.5 * M_PI * y) * (1.0 + 0.3 * std::cos(2.0 * z));
}
double w_exact(double x, double y, double) {
  return 0.4 * std::sin(0.5 * M_PI * y) * std::cos(x);
}

void write_smooth_checkpoint(const ChannelGrid& g, const std::string& path) {
  ChannelFlow flow(g, no_sgs(), MPI_COMM_WORLD);
  FlowState& s = flow.state();
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        s.u(i, j, k) = u_exact(g.x_face(i), g.yc(j), g.z_centre(k));
        s.v(i, j, k) = 0.0;
        s.w(i, j, k) = w_exact(g.x_centre(i), g.yc(j), g.z_face(k));
      }
  s.time = 7.5;
  s.dpdx_drive = 1.25;
  flow.apply_boundary_conditions();
  FlowStatistics stats(g);
  write_checkpoint(path, flow, stats);
}

} // namespace

TEST(InterpolationOfState, SameGridGivesTheSameVelocity) {
  const Comm c;
  const ChannelGrid g(spec(16, 18, 8, 1.6), c.rank(), c.size());
  ChannelFlow source(g, no_sgs(), MPI_COMM_WORLD);
  set_initial_condition(source, {"turbulent", 0.3, 11});
  source.state().time = 3.0;
  FlowStatistics stats(g);
  const std::string path = checkpoint_path("same");
  write_checkpoint(path, source, stats);

  ChannelFlow target(g, no_sgs(), MPI_COMM_WORLD);
  interpolate_checkpoint(path, target);
  double diff = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        diff = std::max({diff, std::abs(target.state().u(i, j, k) - source.state().u(i, j, k)),
                         std::abs(target.state().v(i, j, k) - source.state().v(i, j, k)),
                         std::abs(target.state().w(i, j, k) - source.state().w(i, j, k))});
  EXPECT_LT(c.max(diff), 1e-10);
  EXPECT_DOUBLE_EQ(target.state().time, 3.0);
  EXPECT_LT(max_abs_divergence(g, target.state(), MPI_COMM_WORLD), 1e-9);
  if (c.is_root()) std::filesystem::remove(path);
}

TEST(InterpolationOfState, SecondOrderOntoAFinerStretchedGrid) {
  const Comm c;
  const ChannelGrid fine(spec(48, 40, 24, 2.0), c.rank(), c.size());
  double error[2] = {0.0, 0.0};
  for (int level = 0; level < 2; ++level) {
    const int n = 8 << level;
    const ChannelGrid coarse(spec(2 * n, 2 * n, n, 1.2), c.rank(), c.size());
    const std::string path = checkpoint_path("smooth" + std::to_string(level));
    write_smooth_checkpoint(coarse, path);
    ChannelFlow target(fine, no_sgs(), MPI_COMM_WORLD);
    interpolate_checkpoint(path, target);
    EXPECT_DOUBLE_EQ(target.state().time, 7.5);
    // A held pressure gradient is the case's (1), not the stored run's.
    EXPECT_DOUBLE_EQ(target.state().dpdx_drive, 1.0);
    EXPECT_LT(max_abs_divergence(fine, target.state(), MPI_COMM_WORLD), 1e-9);
    error[level] = std::max(test::max_error(fine, target.state().u, At::UFace, u_exact),
                            test::max_error(fine, target.state().w, At::WFace, w_exact));
    if (c.is_root()) std::filesystem::remove(path);
  }
  const double order = test::observed_order(error[0], error[1]);
  if (c.is_root())
    std::printf("[ state interpolation ] max errors %.3e %.3e, order %.2f\n", error[0], error[1],
                order);
  EXPECT_TRUE(test::order_within(order, 2.0));
  EXPECT_LT(error[1], 2e-2);
}

// A held flow rate starts from the stored run's drive (it adapts from there);
// a held pressure gradient keeps the case's own: a state developed at a flow
// rate (Re_tau 616 at MKM's 590 flow rate) must not drive a 590 run.
TEST(InterpolationOfState, OnlyAHeldFlowRateTakesTheStoredDrive) {
  const Comm c;
  const ChannelGrid g(spec(16, 16, 8, 1.0), c.rank(), c.size());
  const std::string path = checkpoint_path("drive");
  write_smooth_checkpoint(g, path);
  FlowParams flow_rate = no_sgs();
  flow_rate.driving = Driving::FlowRate;
  flow_rate.u_bulk_target = 0.5;
  ChannelFlow held_rate(g, flow_rate, MPI_COMM_WORLD);
  interpolate_checkpoint(path, held_rate);
  EXPECT_DOUBLE_EQ(held_rate.state().dpdx_drive, 1.25);
  ChannelFlow held_gradient(g, no_sgs(), MPI_COMM_WORLD);
  interpolate_checkpoint(path, held_gradient);
  EXPECT_DOUBLE_EQ(held_gradient.state().dpdx_drive, 1.0);
  if (c.is_root()) std::filesystem::remove(path);
}

TEST(InterpolationOfState, AnotherBoxIsRefused) {
  const Comm c;
  const ChannelGrid g(spec(16, 16, 8, 1.0), c.rank(), c.size());
  const std::string path = checkpoint_path("box");
  write_smooth_checkpoint(g, path);
  GridSpec other = spec(16, 16, 8, 1.0);
  other.lz = 2.0;
  const ChannelGrid h(other, c.rank(), c.size());
  ChannelFlow target(h, no_sgs(), MPI_COMM_WORLD);
  EXPECT_THROW(interpolate_checkpoint(path, target), InputError);
  EXPECT_THROW(interpolate_checkpoint(path + ".missing", target), InputError);
  if (c.is_root()) std::filesystem::remove(path);
}

TEST(Checkpoint, NonFiniteStateIsNeitherWrittenNorRead) {
  const Comm c;
  const ChannelGrid g(spec(16, 18, 8, 1.6), c.rank(), c.size());
  const std::string path = checkpoint_path("nonfinite");
  write_smooth_checkpoint(g, path);
  // A NaN in the state: no checkpoint is written, the good one stays.
  ChannelFlow bad(g, no_sgs(), MPI_COMM_WORLD);
  if (c.rank() == c.size() - 1) bad.state().w(3, 4, 0) = std::nan("");
  FlowStatistics stats(g);
  EXPECT_THROW(write_checkpoint(path, bad, stats), NumericalError);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  ChannelFlow back(g, no_sgs(), MPI_COMM_WORLD);
  read_checkpoint(path, back, stats);
  EXPECT_EQ(back.state().time, 7.5);
  // The file corrupted by another hand: refused on every rank, naming the dataset.
  if (c.is_root()) {
    const H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    const H5Handle dset(H5Dopen2(file.get(), "v", H5P_DEFAULT), H5Dclose);
    const H5Handle space(H5Dget_space(dset.get()), H5Sclose);
    const hsize_t at[3] = {2, 5, 7};
    H5Sselect_elements(space.get(), H5S_SELECT_SET, 1, at);
    const hsize_t one = 1;
    const H5Handle mem(H5Screate_simple(1, &one, nullptr), H5Sclose);
    const double inf = std::numeric_limits<double>::infinity();
    H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, &inf);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  try {
    read_checkpoint(path, back, stats);
    ADD_FAILURE() << "a checkpoint holding an infinity was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dataset 'v' holds 1 non-finite value"), std::string::npos)
        << e.what();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (c.is_root()) std::filesystem::remove(path);
}
