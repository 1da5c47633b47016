// Pressure Poisson: the FFT solver inverts L to round-off, PETSc agrees with
// it to its tolerance (multigrid and GAMG), the multigrid's iterations hold
// under refinement, and the projection leaves a divergence at round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "core/halo.hpp"
#include "core/mpi_comm.hpp"
#include "flow/channel_flow.hpp"
#include "flow/initial_condition.hpp"
#include "flow/pressure_multigrid.hpp"
#include "flow/pressure_solver.hpp"
#include "flow/pressure_transfer.hpp"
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

// The PETSc solver with its default preconditioner (the x-z multigrid), with
// GAMG, and the multigrid under GMRES (which keeps its own residual norm).
class PetscPoisson : public ::testing::TestWithParam<std::string> {};

TEST_P(PetscPoisson, AgreesWithFft) {
  const Comm c;
  const ChannelGrid g(stretched_grid(), c.rank(), c.size());
  Field3 rhs(g.nx, g.ny, g.nz_local), a(g.nx, g.ny, g.nz_local), b(g.nx, g.ny, g.nz_local);
  fill_rhs(g, rhs);
  make_pressure_solver("fft", g, MPI_COMM_WORLD, "")->solve(rhs, a);
  auto petsc = make_pressure_solver("petsc", g, MPI_COMM_WORLD, GetParam() + " -ksp_rtol 1e-12");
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
    std::printf(
        "[ petsc    ] '%s': %d Krylov iterations, max|phi_fft - phi_petsc| / max|phi| = %.2e\n",
        GetParam().c_str(), petsc->last_iterations(), rel);
  EXPECT_LT(rel, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Preconditioners, PetscPoisson,
                         ::testing::Values("-ksp_type cg", "-ksp_type cg -pc_type gamg",
                                           "-ksp_type gmres"));

namespace {
int multigrid_iterations(const GridSpec& spec, const std::string& rtol) {
  const Comm c;
  const ChannelGrid g(spec, c.rank(), c.size());
  Field3 rhs(g.nx, g.ny, g.nz_local), phi(g.nx, g.ny, g.nz_local);
  fill_rhs(g, rhs);
  auto solver = make_pressure_solver("petsc", g, MPI_COMM_WORLD, "-ksp_type cg -ksp_rtol " + rtol);
  solver->solve(rhs, phi);
  EXPECT_LT(max_residual(g, phi, rhs), 100.0 * std::stod(rtol));
  return solver->last_iterations();
}
} // namespace

// The point of multigrid: the iterations do not grow as the grid is refined,
// here 4x in every direction with the wall cell 4x thinner (aspect ratio at
// the wall 25 -> 100), where GAMG's iterations grow (53 on the coarse grid).
TEST(Poisson, MultigridIterationsHoldAsTheGridIsRefined) {
  GridSpec coarse = stretched_grid();
  GridSpec fine = coarse;
  fine.nx *= 4;
  fine.ny *= 4;
  fine.nz *= 4;
  fine.stretching = stretching_for_first_cell(fine.ny, 0.0025);
  const int n_coarse = multigrid_iterations(coarse, "1e-10");
  const int n_fine = multigrid_iterations(fine, "1e-10");
  if (Comm().is_root())
    std::printf("[ multigrid ] CG iterations to rtol 1e-10: %d on %dx%dx%d, %d on %dx%dx%d\n",
                n_coarse, coarse.nx, coarse.ny, coarse.nz, n_fine, fine.nx, fine.ny, fine.nz);
  EXPECT_LE(n_coarse, 15);
  EXPECT_LE(n_fine, n_coarse + 3);
}

// The levels of the thesis grid: y kept, x and z coarsened the finer first;
// interpolation reproduces constants, and its transpose gives each coarse cell
// rx * rz fine cells' worth (what the coarse operator's volume scaling assumes);
// the matrix-free transfers are the assembled matrix's products.
TEST(Poisson, MultigridLevelsAndTransfers) {
  const Comm c;
  GridSpec spec;
  spec.nx = 120;
  spec.ny = 12; // y is never coarsened: a few cells keep the test small
  spec.nz = 100;
  spec.stretching = stretching_for_first_cell(spec.ny, 0.01);
  const ChannelGrid g(spec, c.rank(), c.size());
  const std::vector<PressureLevel> levels = pressure_levels(g);
  ASSERT_GE(levels.size(), 4u);
  EXPECT_EQ(levels[1].nx, 60);
  EXPECT_EQ(levels[1].nz, 50);
  EXPECT_EQ(levels[2].nx, 30);
  EXPECT_EQ(levels[2].nz, 25);
  EXPECT_LE(levels.back().nx * levels.back().nz, 16);
  int matrix_free_checked = 0;
  for (std::size_t l = 1; l < levels.size(); ++l) {
    const PressureLevel &fine = levels[l - 1], &coarse = levels[l];
    EXPECT_EQ(fine.nx, coarse.nx * coarse.rx);
    EXPECT_EQ(fine.nz, coarse.nz * coarse.rz);
    EXPECT_LE(coarse.dx, 2.0 * coarse.dz * std::max(coarse.rx, coarse.rz));
    auto p = assemble_interpolation(g, fine, coarse, MPI_COMM_WORLD);
    Vec ones_coarse = nullptr, ones_fine = nullptr;
    MatCreateVecs(p.get(), &ones_coarse, &ones_fine);
    VecSet(ones_coarse, 1.0);
    MatMult(p.get(), ones_coarse, ones_fine);
    PetscReal lo = 0.0, hi = 0.0;
    VecMin(ones_fine, nullptr, &lo);
    VecMax(ones_fine, nullptr, &hi);
    EXPECT_NEAR(lo, 1.0, 1e-14);
    EXPECT_NEAR(hi, 1.0, 1e-14);
    VecSet(ones_fine, 1.0);
    MatMultTranspose(p.get(), ones_fine, ones_coarse);
    VecMin(ones_coarse, nullptr, &lo);
    VecMax(ones_coarse, nullptr, &hi);
    EXPECT_NEAR(lo, coarse.rx * coarse.rz, 1e-12);
    EXPECT_NEAR(hi, coarse.rx * coarse.rz, 1e-12);
    // The matrix-free transfer (ratios 1 and 2) is the same product and transpose.
    if (PressureTransfer::applies(coarse) && coarse.nz >= c.size()) {
      PressureTransfer free(g, fine, coarse, MPI_COMM_WORLD);
      Vec x_coarse = nullptr, x_fine = nullptr, y_fine = nullptr, y_coarse = nullptr;
      MatCreateVecs(p.get(), &x_coarse, &x_fine);
      VecDuplicate(x_fine, &y_fine);
      VecDuplicate(x_coarse, &y_coarse);
      PetscRandom random = nullptr;
      PetscRandomCreate(MPI_COMM_WORLD, &random);
      VecSetRandom(x_coarse, random);
      VecSetRandom(x_fine, random);
      // max |free(in) - expected| over the cells, free writing into a fresh vector.
      auto difference = [](Vec in, Vec expected, auto free_product) {
        Vec mine = nullptr;
        VecDuplicate(expected, &mine);
        VecSet(mine, 0.0);
        const PetscScalar* read = nullptr;
        PetscScalar* written = nullptr;
        VecGetArrayRead(in, &read);
        VecGetArray(mine, &written);
        free_product(read, written);
        VecRestoreArray(mine, &written);
        VecRestoreArrayRead(in, &read);
        VecAXPY(mine, -1.0, expected);
        PetscReal d = 0.0;
        VecNorm(mine, NORM_INFINITY, &d);
        VecDestroy(&mine);
        return d;
      };
      MatMult(p.get(), x_coarse, y_fine);
      EXPECT_LT(difference(x_coarse, y_fine,
                           [&](const double* in, double* out) { free.interpolate_add(in, out); }),
                1e-14)
          << "interpolation, level " << l;
      MatMultTranspose(p.get(), x_fine, y_coarse);
      EXPECT_LT(difference(x_fine, y_coarse,
                           [&](const double* in, double* out) { free.restrict_to(in, out); }),
                1e-13)
          << "restriction, level " << l;
      ++matrix_free_checked;
      for (Vec* v : {&x_coarse, &x_fine, &y_fine, &y_coarse})
        VecDestroy(v);
      PetscRandomDestroy(&random);
    }
    VecDestroy(&ones_coarse);
    VecDestroy(&ones_fine);
  }
  // 120x100 -> 60x50 -> 30x25 on one rank; on two, 60x50's 25 + 25 planes do
  // not halve, so only the first transfer is matrix-free.
  EXPECT_GE(matrix_free_checked, c.size() == 1 ? 2 : 1);
}

class ProjectionTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ProjectionTest, DivergenceAtRoundOff) {
  const Comm c;
  GridSpec spec = stretched_grid();
  const ChannelGrid g(spec, c.rank(), c.size());
  FlowParams p;
  p.re_tau = 180.0;
  p.pressure_solver = GetParam();
  p.petsc_options = "-ksp_type cg -ksp_rtol 1e-13";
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
