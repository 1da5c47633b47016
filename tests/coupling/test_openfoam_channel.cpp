// OpenFOAM channel fields as replay snapshots: a synthetic case on a
// structured mesh (cells listed out of order, lengths in metres, h = 0.5 m)
// mapped onto salto's grid, second order in the mesh spacing, with its times
// and velocities scaled to channel units; bad input refused naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "coupling/openfoam_channel.hpp"
#include "flow_test_utils.hpp"
#include "order_check.hpp"

using namespace salto;
using salto::test::At;
namespace fs = std::filesystem;

namespace {

constexpr double kH = 0.5, kUtau = 0.02; // m, m/s

// Channel-unit velocity: zero at both walls, periodic in x (4h) and z (2h).
double u_exact(double x, double y, double z) {
  return std::sin(0.5 * M_PI * y) * (10.0 + std::cos(0.5 * M_PI * x) * std::sin(M_PI * z));
}
double v_exact(double x, double y, double) {
  return 0.3 * std::sin(M_PI * y) * std::sin(0.5 * M_PI * x);
}
double w_exact(double, double y, double z) {
  return 0.5 * std::sin(0.5 * M_PI * y) * std::cos(M_PI * z);
}

void write_field(const fs::path& file, const char* object, const std::vector<double>& xyz) {
  std::ofstream f(file);
  f << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       "
       "volVectorField;\n"
    << "    object      " << object << ";\n}\n\ndimensions      [0 1 -1 0 0 0 0];\n\n"
    << "internalField   nonuniform List<vector> \n"
    << xyz.size() / 3 << "\n(\n";
  for (std::size_t n = 0; n < xyz.size(); n += 3)
    f << '(' << xyz[n] << ' ' << xyz[n + 1] << ' ' << xyz[n + 2] << ")\n";
  f << ")\n;\n\nboundaryField\n{\n}\n";
}

// A case with nx x ny x nz cells (y graded toward the walls), times 0
// (uniform U), 10 and 20 s; the cells listed in a shuffled order.
fs::path write_case(const std::string& tag, int nx, int ny, int nz) {
  const fs::path dir =
      fs::temp_directory_path() / ("salto_foam_" + tag + "_np" + std::to_string(Comm().size()));
  if (Comm().is_root()) {
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict") << "FoamFile\n{\n}\n";
    fs::create_directories(dir / "0");
    std::ofstream(dir / "0" / "U") << "FoamFile\n{\n}\ninternalField   uniform (0.1 0 0);\n";
    std::vector<double> c, u;
    const double dx = 4.0 / nx, dz = 2.0 / nz; // in h
    for (int q = 0; q < nx * ny * nz; ++q) {
      const int n = (q * 7919) % (nx * ny * nz); // a permutation (7919 prime, coprime to sizes)
      const int i = n % nx, j = (n / nx) % ny, k = n / (nx * ny);
      const double eta = -1.0 + 2.0 * (j + 0.5) / ny;
      const double y = 1.0 + std::tanh(1.5 * eta) / std::tanh(1.5); // in (0, 2)
      const double x = (i + 0.5) * dx, z = (k + 0.5) * dz;
      c.insert(c.end(), {x * kH, y * kH, z * kH});
      u.insert(u.end(),
               {u_exact(x, y, z) * kUtau, v_exact(x, y, z) * kUtau, w_exact(x, y, z) * kUtau});
    }
    for (const char* t : {"10", "20"}) {
      fs::create_directories(dir / t);
      write_field(dir / t / "U", "U", u);
    }
    write_field(dir / "10" / "C", "C", c);
  }
  Comm().barrier();
  return dir;
}

GridSpec salto_grid() {
  return test::channel_spec(24, 30, 16, 4.0, 2.0, 2.0);
}

// The trilinear mapping's error bound on a mesh of nx x ny x nz cells:
// (hx^2 max|f_xx| + hy^2 max|f_yy| + hz^2 max|f_zz|) / 8, with the largest
// second derivatives of the three fields above and the widest y cell of the
// graded mesh (its centre: dy/d eta = 1.5 / tanh(1.5) there).
double trilinear_bound(int nx, int ny, int nz) {
  const double k = 0.5 * M_PI, hx = 4.0 / nx, hz = 2.0 / nz;
  const double hy = (2.0 / ny) * 1.5 / std::tanh(1.5);
  const double fxx = k * k, fyy = 11.0 * k * k, fzz = M_PI * M_PI; // u's, the largest of u, v, w
  return (hx * hx * fxx + hy * hy * fyy + hz * hz * fzz) / 8.0;
}

} // namespace

TEST(InterpolationOfOpenFoam, SecondOrderOntoSaltoGridInChannelUnits) {
  const Comm c;
  const ChannelGrid g(salto_grid(), c.rank(), c.size());
  double error[3] = {0.0, 0.0, 0.0};
  for (int level = 0; level < 3; ++level) {
    const int n = 8 << level;
    const fs::path dir = write_case("order" + std::to_string(level), n, 2 * n, n);
    const OpenFoamChannel foam(dir.string(), g, kUtau, kH);
    ASSERT_EQ(foam.times().size(), 2U); // the uniform 0/U is left out
    EXPECT_NEAR(foam.times()[0], 10.0 * kUtau / kH, 1e-12);
    EXPECT_NEAR(foam.times()[1], 20.0 * kUtau / kH, 1e-12);
    FlowState s(g);
    foam.read(1, WallCondition::NoSlip, WallCondition::NoSlip, MPI_COMM_WORLD, s);
    error[level] = std::max({test::max_error(g, s.u, At::UFace, u_exact),
                             test::max_error(g, s.v, At::VFace, v_exact),
                             test::max_error(g, s.w, At::WFace, w_exact)});
    if (c.is_root()) {
      std::printf("[ openfoam mapping ] %d x %d x %d cells: max error %.3e, trilinear bound %.3e\n",
                  n, 2 * n, n, error[level], trilinear_bound(n, 2 * n, n));
      fs::remove_all(dir);
    }
    EXPECT_LT(error[level], trilinear_bound(n, 2 * n, n));
  }
  // The order over the whole range: from one level to the next the salto points
  // sit at other places within the mesh's cells, so a maximum over them moves
  // by more than the h^2 trend (orders 2.31 then 1.56; 1.93 over both).
  EXPECT_TRUE(test::order_within(test::observed_order(error[0], error[2], 4.0), 2.0));
}

TEST(InterpolationOfOpenFoam, BadInputIsRefusedNamingTheFile) {
  const Comm c;
  const ChannelGrid g(salto_grid(), c.rank(), c.size());
  const fs::path dir = write_case("bad", 8, 8, 4);
  auto refused = [&](const std::function<void()>& f, const std::string& text) {
    try {
      f();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "not refused: " << text;
  };
  // Another box: the case's lz = 3 against the mesh's 2.
  GridSpec other = salto_grid();
  other.lz = 3.0;
  const ChannelGrid h(other, c.rank(), c.size());
  refused([&] { OpenFoamChannel(dir.string(), h, kUtau, kH); }, "OpenFOAM box");
  refused([&] { OpenFoamChannel(dir.string(), g, 0.0, kH); }, "openfoam_u_tau");
  refused([&] { OpenFoamChannel((dir / "10").string(), g, kUtau, kH); }, "not an OpenFOAM case");
  c.barrier();
  if (c.is_root()) {
    // A U with fewer cells than C, then a binary field.
    std::ofstream(dir / "20" / "U")
        << "FoamFile\n{\n format ascii;\n}\n"
        << "internalField   nonuniform List<vector> 1\n(\n(1 2 3)\n)\n;\n";
  }
  c.barrier();
  const OpenFoamChannel foam(dir.string(), g, kUtau, kH);
  FlowState s(g);
  refused([&] { foam.read(1, WallCondition::NoSlip, WallCondition::NoSlip, MPI_COMM_WORLD, s); },
          (dir / "20" / "U").string());
  c.barrier();
  if (c.is_root()) {
    std::ofstream(dir / "20" / "U") << "FoamFile\n{\n    format      binary;\n}\n"
                                    << "internalField   nonuniform List<vector> 1\n(\n";
  }
  c.barrier();
  refused([&] { foam.read(1, WallCondition::NoSlip, WallCondition::NoSlip, MPI_COMM_WORLD, s); },
          "binary");
  c.barrier();
  if (c.is_root()) {
    fs::remove(dir / "10" / "C");
  }
  c.barrier();
  refused([&] { OpenFoamChannel(dir.string(), g, kUtau, kH); }, "writeCellCentres");
  c.barrier();
  if (c.is_root()) fs::remove_all(dir);
}
