// Interpolation of the staggered fields at particle positions: exact for
// trilinear fields (across slab faces), second order for smooth periodic
// fields everywhere (across the periodic seams too), on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "core/halo.hpp"
#include "core/mpi_comm.hpp"
#include "coupling/les_sampler.hpp"
#include "coupling/staggered_interpolation.hpp"
#include "order_check.hpp"

using namespace salto;

namespace {
using Fn = std::function<double(double, double, double)>;

void fill(const ChannelGrid& g, Field3& f, Staggering where, const Fn& fn) {
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = -1; j <= g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = where == Staggering::UFace ? g.x_face(i) : g.x_centre(i);
        const double z = where == Staggering::WFace ? g.z_face(k) : g.z_centre(k);
        const double y = where == Staggering::VFace ? (j >= 0 ? g.y_face[j] : 0.0) : g.yc(j);
        f(i, j, k) = fn(x, y, z);
      }
  exchange_halo(f, MPI_COMM_WORLD);
}

GridSpec spec(int n) {
  GridSpec s;
  s.nx = 2 * n;
  s.ny = n;
  s.nz = n;
  s.lx = 4.0;
  s.lz = 2.0;
  s.stretching = 1.4;
  return s;
}

// Max error over random points of this rank's slab (x and z restricted when `interior`).
double max_error(int n, Staggering where, const Fn& fn, bool interior) {
  const Comm c;
  const ChannelGrid g(spec(n), c.rank(), c.size());
  Field3 f(g.nx, g.ny, g.nz_local);
  fill(g, f, where, fn);
  const StaggeredInterpolator interp(g);
  std::mt19937_64 rng(42 + c.rank());
  const double z0 = g.k0 * g.dz, z1 = (g.k0 + g.nz_local) * g.dz;
  std::uniform_real_distribution<double> ux(interior ? 1.01 * g.dx : 0.0,
                                            interior ? g.lx - 1.01 * g.dx : g.lx);
  std::uniform_real_distribution<double> uy(0.01, 1.99);
  std::uniform_real_distribution<double> uz(interior ? std::max(z0, 1.01 * g.dz) : z0,
                                            interior ? std::min(z1, g.lz - 1.01 * g.dz) : z1);
  double e = 0.0;
  for (int q = 0; q < 2000; ++q) {
    const Vec3 r(ux(rng), uy(rng), uz(rng));
    EXPECT_TRUE(interp.owns(r.z()));
    e = std::max(e, std::abs(interp.value(f, where, r) - fn(r.x(), r.y(), r.z())));
  }
  // The slab faces: points just either side of this rank's lower face.
  for (double dzf : {-1e-9, 1e-9}) {
    const double z = z0 + dzf;
    if (!interp.owns(z) || (interior && (z < 1.01 * g.dz || z > g.lz - 1.01 * g.dz))) continue;
    const Vec3 r(0.37 * g.lx, 0.7, z);
    e = std::max(e, std::abs(interp.value(f, where, r) - fn(r.x(), r.y(), r.z())));
  }
  return c.max(e);
}
} // namespace

TEST(Interpolation, ExactForTrilinearFields) {
  const Fn tri = [](double x, double y, double z) {
    return (1 + 0.3 * x) * (2 - 0.7 * y) * (1 + 0.5 * z) + 0.1 * x * y;
  };
  for (auto where : {Staggering::UFace, Staggering::VFace, Staggering::WFace, Staggering::Centre})
    EXPECT_LT(max_error(8, where, tri, true), 1e-13) << static_cast<int>(where);
}

TEST(Interpolation, SecondOrderForSmoothPeriodicFieldsAcrossSeams) {
  const Fn smooth = [](double x, double y, double z) {
    return std::sin(2 * M_PI * x / 4.0 + 0.3) * std::cos(2 * M_PI * z / 2.0) * (1 + std::sin(y));
  };
  for (auto where : {Staggering::UFace, Staggering::VFace, Staggering::WFace, Staggering::Centre}) {
    const double e1 = max_error(8, where, smooth, false), e2 = max_error(16, where, smooth, false),
                 e3 = max_error(32, where, smooth, false);
    const double order = std::log(e2 / e3) / std::log(2.0);
    if (Comm().is_root())
      std::printf("[ interpolation %d ] errors %.3e %.3e %.3e, order %.2f\n",
                  static_cast<int>(where), e1, e2, e3, order);
    EXPECT_TRUE(test::order_within(order, 2.0));
  }
}

TEST(Interpolation, CubicIsFourthOrderAcrossSlabsAndSeams) {
  // Velocity-like fields with two ghost planes in z, as the LES snapshots hold.
  const Fn smooth = [](double x, double y, double z) {
    return std::sin(2 * M_PI * x / 4.0 + 0.3) * std::cos(2 * M_PI * z / 2.0) * (1 + std::sin(y));
  };
  auto error = [&](int n, Staggering where) {
    const Comm c;
    const ChannelGrid g(spec(n), c.rank(), c.size());
    Field3 f(g.nx, g.ny, g.nz_local), wide(g.nx, g.ny, g.nz_local, 2);
    fill(g, f, where, smooth);
    // Fill the widened field directly from the function (planes -2..nzl+1).
    for (int k = -2; k <= g.nz_local + 1; ++k)
      for (int j = -1; j <= g.ny; ++j)
        for (int i = -1; i <= g.nx; ++i) {
          const double x = where == Staggering::UFace ? g.x_face(i) : g.x_centre(i);
          const double z = where == Staggering::WFace ? g.z_face(k) : g.z_centre(k);
          const double y = where == Staggering::VFace ? (j >= 0 ? g.y_face[j] : 0.0) : g.yc(j);
          wide(i, j, k) = smooth(x, y, z);
        }
    const StaggeredInterpolator interp(g);
    std::mt19937_64 rng(7 + c.rank());
    const double z0 = g.k0 * g.dz, z1 = (g.k0 + g.nz_local) * g.dz;
    std::uniform_real_distribution<double> ux(0.0, g.lx), uy(0.05, 1.95), uz(z0, z1);
    double e = 0.0;
    for (int q = 0; q < 2000; ++q) {
      const Vec3 r(ux(rng), uy(rng), uz(rng));
      e = std::max(e, std::abs(interp.cubic_value(wide, where, r) - smooth(r.x(), r.y(), r.z())));
    }
    return c.max(e);
  };
  for (auto where : {Staggering::UFace, Staggering::VFace, Staggering::WFace}) {
    const double e1 = error(8, where), e2 = error(16, where), e3 = error(32, where);
    const double order = std::log(e2 / e3) / std::log(2.0);
    if (Comm().is_root())
      std::printf("[ cubic interpolation %d ] errors %.3e %.3e %.3e, order %.2f\n",
                  static_cast<int>(where), e1, e2, e3, order);
    EXPECT_TRUE(test::order_within(order, 4.0));
  }
}

namespace {
GridSpec small_stretched_grid() {
  GridSpec s;
  s.nx = 8, s.ny = 32, s.nz = 8, s.stretching = 1.5;
  return s;
}

// u = y + offset on every node, ghosts included (v = w = 0).
void fill_u_linear_in_y(const ChannelGrid& g, double offset, FlowState& st) {
  for (int k = -1; k <= g.nz_local; ++k)
    for (int j = -1; j <= g.ny; ++j)
      for (int i = -1; i <= g.nx; ++i)
        st.u(i, j, k) = g.yc(j) + offset;
}
} // namespace

TEST(Interpolation, GrainsSeeTheRoughLayerCrestsAsTheirBed) {
  // u = y (channel units, exact for trilinear interpolation): a grain at
  // height y_p above the crests of a roughness layer h_r deep samples
  // u = h_r + y_p d/h, and the two-way source puts its momentum there.
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  FlowState st(g);
  fill_u_linear_in_y(g, 0.0, st);
  FlowLevels levels(g, SampleNeeds{false, false, false});
  levels.hold(st, MPI_COMM_WORLD);
  const double d_over_h = 0.05, crest = 0.1;
  SnapshotSampler sampler(g, d_over_h, 0.0, false, crest);
  sampler.set_levels(&levels);
  double worst = 0.0;
  for (double yp : {0.5, 1.0, 2.0, 7.5}) {
    const double z = (g.k0 + 0.5 * g.nz_local) * g.dz / d_over_h; // inside this rank's slab
    const FluidSample f = sampler.sample(Vec3(3.0, yp, z), 0.0, SampleNeeds{false, false, false});
    worst = std::max(worst, std::abs(f.u.x() - (crest + yp * d_over_h)));
  }
  EXPECT_LT(c.max(worst), 1e-12);
}

TEST(Interpolation, LevelsAlternateSlotsAndHoldOnlyTheRowsAskedFor) {
  // Two levels of u = y + t (exact for trilinear in space, linear in time):
  // a grain between them reads y + t and du/dt = 1; the rows written up to
  // a height give the same values below it as every row, and a read above
  // them is refused, not answered from stale rows.
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  FlowState st(g);
  auto fill = [&](double t) {
    st.time = t;
    fill_u_linear_in_y(g, t, st);
  };
  const SampleNeeds needs{false, false, true};
  FlowLevels all(g, needs), low(g, needs);
  const double d_over_h = 0.05, top = 0.3;
  for (const double t : {0.0, 0.1, 0.2}) { // the third push reuses the first slot
    fill(t);
    if (t == 0.0) {
      all.hold(st, MPI_COMM_WORLD);
      low.hold(st, MPI_COMM_WORLD);
    } else {
      all.push(st, MPI_COMM_WORLD);
      low.push(st, MPI_COMM_WORLD, top);
    }
  }
  SnapshotSampler from_all(g, d_over_h, 0.0), from_low(g, d_over_h, 0.0);
  from_all.set_levels(&all);
  from_low.set_levels(&low);
  const double z = (g.k0 + 0.5 * g.nz_local) * g.dz / d_over_h;
  double worst = 0.0;
  for (double yp : {0.5, 2.0, 5.0}) { // y <= 0.25 h
    const double t = 0.15 / d_over_h; // channel time 0.15
    const FluidSample a = from_all.sample(Vec3(3.0, yp, z), t, needs);
    const FluidSample b = from_low.sample(Vec3(3.0, yp, z), t, needs);
    worst = std::max({worst, std::abs(a.u.x() - (yp * d_over_h + 0.15)),
                      std::abs(b.u.x() - a.u.x()), std::abs(a.dudt.x() - d_over_h)});
  }
  EXPECT_LT(c.max(worst), 1e-12);
  EXPECT_THROW((void)from_low.sample(Vec3(3.0, 1.0 / d_over_h, z), 0.0, needs), std::logic_error);
  EXPECT_NO_THROW((void)from_all.sample(Vec3(3.0, 1.0 / d_over_h, z), 0.0, needs));
}

TEST(Interpolation, SinglePrecisionSamplesAgreeWithDoubleToFloatRounding) {
  // A smooth three-component field at two times: the single-precision copy
  // reads every sampled quantity within float rounding of the double one
  // (relative 1e-6 of the field's size), and does differ from it.
  const Comm c;
  const ChannelGrid g(small_stretched_grid(), c.rank(), c.size());
  FlowState st(g);
  auto fill = [&](double t) {
    st.time = t;
    for (int k = -1; k <= g.nz_local; ++k)
      for (int j = -1; j <= g.ny; ++j)
        for (int i = -1; i <= g.nx; ++i) {
          const double x = i * g.dx, y = g.yc(j), z = (g.k0 + k) * g.dz;
          st.u(i, j, k) = 1.3 + std::sin(x + t) * y * (2.0 - y);
          st.v(i, j, k) = 0.2 * std::cos(z - t) * y * (2.0 - y);
          st.w(i, j, k) = 0.3 * std::sin(x + z) * (1.0 + y);
        }
  };
  const SampleNeeds all;
  FlowLevels levels(g, all, true);
  fill(0.0);
  levels.hold(st, MPI_COMM_WORLD);
  fill(0.1);
  levels.push(st, MPI_COMM_WORLD);
  const double d_over_h = 0.05;
  SnapshotSampler exact(g, d_over_h, 0.0), single(g, d_over_h, 0.0, false, 0.0, true);
  exact.set_levels(&levels);
  single.set_levels(&levels);
  std::mt19937_64 rng(3);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  double worst = 0.0, largest_gap = 0.0;
  for (int n = 0; n < 200; ++n) {
    const double z = (g.k0 + uniform(0.0, g.nz_local)) * g.dz / d_over_h;
    const Vec3 x(uniform(0.0, g.lx / d_over_h), uniform(0.5, 8.0), z);
    const double t = uniform(0.0, 0.1) / d_over_h;
    const FluidSample a = exact.sample(x, t, all), b = single.sample(x, t, all);
    for (const auto& [p, q] :
         {std::pair{a.u, b.u}, std::pair{a.u_top, b.u_top}, std::pair{a.u_bottom, b.u_bottom},
          std::pair{a.vorticity, b.vorticity}, std::pair{a.dudt, b.dudt}}) {
      worst = std::max(worst, (p - q).norm() / std::max(1.0, p.norm()));
      largest_gap = std::max(largest_gap, (p - q).norm());
    }
  }
  EXPECT_LT(c.max(worst), 1e-6);
  EXPECT_GT(c.max(largest_gap), 0.0);
  // A single-precision sampler refuses levels without the copy.
  FlowLevels doubles_only(g, all);
  doubles_only.hold(st, MPI_COMM_WORLD);
  EXPECT_THROW(single.set_levels(&doubles_only), std::logic_error);
}
