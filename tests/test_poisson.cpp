// Pressure Poisson: the FFT solver inverts L to round-off, PETSc agrees with
// it to its tolerance, and the projection leaves a divergence at round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "core/halo.hpp"
#include "core/mpi_comm.hpp"
#include "flow/channel_flow.hpp"
#include "flow/initial_condition.hpp"
#include "flow/pressure_solver.hpp"
#include "flow/projection.hpp"

using namespace salto;

namespace {
GridSpec stretched_grid() {
  GridSpec s;
  s.nx = 16;
  s.ny = 24;
  s.nz = 12;
  s.lx = 4.0;
  s.lz = 2.0;
  s.stretching = stretching_for_first_cell(s.ny, 0.01);
  return s;
}

// A right-hand side with zero volume-weighted mean, as D(u*) has.
void fill_rhs(const ChannelGrid& g, Field3& rhs) {
  double sum = 0.0, vol = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = g.x_centre(i), y = g.yc(j), z = g.z_centre(k);
        rhs(i, j, k) = std::cos(2 * M_PI * x / g.lx) * y * y + std::sin(4 * M_PI * z / g.lz) +
                       std::cos(M_PI * y) * std::sin(2 * M_PI * (x / g.lx + z / g.lz)) + y;
        sum += rhs(i, j, k) * g.cell_volume(j);
        vol += g.cell_volume(j);
      }
  const Comm c;
  const double mean = c.sum(sum) / c.sum(vol);
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        rhs(i, j, k) -= mean;
}

// max |L phi - rhs| relative to the size of the terms summed in L phi, the
// scale at which round-off lives (the wall cells make L's diagonal ~1/dy_min^2).
double max_residual(const ChannelGrid& g, Field3& phi, const Field3& rhs) {
  exchange_halo(phi, MPI_COMM_WORLD);
  Field3 lphi(g.nx, g.ny, g.nz_local);
  apply_pressure_laplacian(g, phi, lphi);
  double r = 0.0, s = 0.0, p = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        r = std::max(r, std::abs(lphi(i, j, k) - rhs(i, j, k)));
        s = std::max(s, std::abs(rhs(i, j, k)));
        p = std::max(p, std::abs(phi(i, j, k)));
      }
  const Comm c;
  const double diag = 2.0 / (g.dx * g.dx) + 2.0 / (g.dz * g.dz) + 2.0 / (g.dyf(1) * g.dyc(0));
  return c.max(r) / (c.max(s) + diag * c.max(p));
}
} // namespace

TEST(Poisson, FftInvertsTheDiscreteOperator) {
  const Comm c;
  const ChannelGrid g(stretched_grid(), c.rank(), c.size());
  Field3 rhs(g.nx, g.ny, g.nz_local), phi(g.nx, g.ny, g.nz_local);
  fill_rhs(g, rhs);
  auto solver = make_pressure_solver("fft", g, MPI_COMM_WORLD, "");
  solver->solve(rhs, phi);
  const double res = max_residual(g, phi, rhs);
  if (c.is_root())
    std::printf("[ fft      ] residual max|L phi - rhs| / (max|rhs| + diag max|phi|) = %.2e\n",
                res);
  EXPECT_LT(res, 1e-14);
}

TEST(Poisson, PetscAgreesWithFft) {
  const Comm c;
  const ChannelGrid g(stretched_grid(), c.rank(), c.size());
  Field3 rhs(g.nx, g.ny, g.nz_local), a(g.nx, g.ny, g.nz_local), b(g.nx, g.ny, g.nz_local);
  fill_rhs(g, rhs);
  make_pressure_solver("fft", g, MPI_COMM_WORLD, "")->solve(rhs, a);
  auto petsc = make_pressure_solver("petsc", g, MPI_COMM_WORLD,
                                    "-ksp_type cg -pc_type gamg -ksp_rtol 1e-12");
  petsc->solve(rhs, b);
  EXPECT_GT(petsc->last_iterations(), 0);
  EXPECT_LT(max_residual(g, b, rhs), 1e-11);
  // Equal up to a constant: compare after removing the volume-weighted means.
  double ma = 0.0, mb = 0.0, vol = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        ma += a(i, j, k) * g.cell_volume(j);
        mb += b(i, j, k) * g.cell_volume(j);
        vol += g.cell_volume(j);
      }
  ma = c.sum(ma) / c.sum(vol);
  mb = c.sum(mb) / c.sum(vol);
  double diff = 0.0, scale = 0.0;
  for (int k = 0; k < g.nz_local; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        diff = std::max(diff, std::abs((a(i, j, k) - ma) - (b(i, j, k) - mb)));
        scale = std::max(scale, std::abs(a(i, j, k) - ma));
      }
  const double rel = c.max(diff) / c.max(scale);
  if (c.is_root())
    std::printf("[ petsc    ] %d CG+GAMG iterations, max|phi_fft - phi_petsc| / max|phi| = %.2e\n",
                petsc->last_iterations(), rel);
  EXPECT_LT(rel, 1e-9);
}

class ProjectionTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ProjectionTest, DivergenceAtRoundOff) {
  const Comm c;
  GridSpec spec = stretched_grid();
  const ChannelGrid g(spec, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 180.0;
  p.pressure_solver = GetParam();
  p.petsc_options = "-ksp_type cg -pc_type gamg -ksp_rtol 1e-13";
  ChannelFlow flow(g, p, MPI_COMM_WORLD);
  set_initial_condition(flow, {"turbulent", 0.5, 7}); // ends with a projection
  const double before = max_abs_divergence(g, flow.state(), MPI_COMM_WORLD);
  flow.step();
  flow.step();
  const double after = max_abs_divergence(g, flow.state(), MPI_COMM_WORLD);
  // Scale: velocity over the smallest cell.
  const double scale = 20.0 / g.dyc(0);
  if (c.is_root())
    std::printf("[ %-8s ] max|div u| / (U/dy_min) after projection: %.2e, after 2 steps: %.2e\n",
                GetParam().c_str(), before / scale, after / scale);
  const double tol = GetParam() == "fft" ? 1e-13 : 1e-10;
  EXPECT_LT(before / scale, tol);
  EXPECT_LT(after / scale, tol);
}

INSTANTIATE_TEST_SUITE_P(Solvers, ProjectionTest, ::testing::Values("fft", "petsc"));
