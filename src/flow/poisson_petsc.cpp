#include "flow/poisson_petsc.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace salto {

namespace {
void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw std::runtime_error(std::string("PETSc failed in ") + what);
}
} // namespace

std::string& command_line_petsc_options() {
  static std::string options;
  return options;
}

PetscSession::PetscSession() {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (!initialized) {
    check(PetscInitializeNoArguments(), "PetscInitialize");
    owns_ = true;
    // salto reports its own errors and leaves signals to the system: PETSc's
    // handler turned SIGPIPE and SIGSEGV into exit 59 even for the fft solver.
    PetscPopSignalHandler();
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  }
}

PetscSession::~PetscSession() {
  if (owns_) PetscFinalize();
}

PetscPoissonSolver::PetscPoissonSolver(const ChannelGrid& grid, MPI_Comm comm,
                                       const std::string& options)
    : grid_(grid) {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (!initialized) throw std::logic_error("the petsc solver needs a live PetscSession");
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz;
  check(DMDACreate3d(comm, DM_BOUNDARY_PERIODIC, DM_BOUNDARY_NONE, DM_BOUNDARY_PERIODIC,
                     DMDA_STENCIL_STAR, nx, ny, nz, 1, 1, grid.nranks, 1, 1, nullptr, nullptr,
                     grid.slab_sizes.data(), da_.out()),
        "DMDACreate3d");
  check(DMSetUp(da_.get()), "DMSetUp");
  check(DMCreateMatrix(da_.get(), matrix_.out()), "DMCreateMatrix");
  check(DMCreateGlobalVector(da_.get(), rhs_.out()), "DMCreateGlobalVector");
  check(VecDuplicate(rhs_.get(), solution_.out()), "VecDuplicate");

  // Rows scaled by the cell volume so the matrix is symmetric; sign flipped so
  // it is positive semi-definite for CG.
  const double dx2 = 1.0 / (grid.dx * grid.dx), dz2 = 1.0 / (grid.dz * grid.dz);
  for (int k = grid.k0; k < grid.k0 + grid.nz_local; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        MatStencil row{};
        row.i = i;
        row.j = j;
        row.k = k;
        MatStencil cols[7];
        PetscScalar vals[7];
        int n = 0;
        const double vol = grid.cell_volume(j);
        const double south = j > 0 ? 1.0 / (grid.dyf(j) * grid.dyc(j)) : 0.0;
        const double north = j < ny - 1 ? 1.0 / (grid.dyf(j + 1) * grid.dyc(j)) : 0.0;
        auto add = [&](int ci, int cj, int ck, double v) {
          cols[n].i = ci;
          cols[n].j = cj;
          cols[n].k = ck;
          vals[n++] = -vol * v;
        };
        add(i, j, k, -2.0 * dx2 - 2.0 * dz2 - south - north);
        add(i - 1, j, k, dx2);
        add(i + 1, j, k, dx2);
        add(i, j, k - 1, dz2);
        add(i, j, k + 1, dz2);
        if (j > 0) add(i, j - 1, k, south);
        if (j < ny - 1) add(i, j + 1, k, north);
        check(MatSetValuesStencil(matrix_.get(), 1, &row, n, cols, vals, INSERT_VALUES),
              "MatSetValuesStencil");
      }
  check(MatAssemblyBegin(matrix_.get(), MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(matrix_.get(), MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  check(MatNullSpaceCreate(comm, PETSC_TRUE, 0, nullptr, null_space_.out()), "MatNullSpaceCreate");
  check(MatSetNullSpace(matrix_.get(), null_space_.get()), "MatSetNullSpace");

  check(KSPCreate(comm, ksp_.out()), "KSPCreate");
  check(KSPSetOperators(ksp_.get(), matrix_.get(), matrix_.get()), "KSPSetOperators");
  check(KSPSetType(ksp_.get(), KSPCG), "KSPSetType");
  PC pc = nullptr;
  check(KSPGetPC(ksp_.get(), &pc), "KSPGetPC");
  check(PCSetType(pc, PCGAMG), "PCSetType");
  check(KSPSetTolerances(ksp_.get(), 1e-12, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  // Precedence, lowest first: the case file, $PETSC_OPTIONS, the command line.
  const char* env = std::getenv("PETSC_OPTIONS");
  const std::string sources = "key 'flow.pressure.petsc_options' ('" + options +
                              "'), $PETSC_OPTIONS ('" + std::string(env ? env : "") +
                              "') or the command line ('" + command_line_petsc_options() + "')";
  if (PetscOptionsInsertString(nullptr, options.c_str()) != 0)
    throw InputError("key 'flow.pressure.petsc_options': PETSc cannot read '" + options + "'");
  if (env && PetscOptionsInsertString(nullptr, env) != 0)
    throw InputError(std::string("$PETSC_OPTIONS: PETSc cannot read '") + env + "'");
  if (PetscOptionsInsertString(nullptr, command_line_petsc_options().c_str()) != 0)
    throw InputError("PETSc cannot read the command-line options '" + command_line_petsc_options() +
                     "'");
  // A bad type or value shows up here: an input error naming where options come from.
  auto check_option = [&](PetscErrorCode code) {
    if (code == 0) return;
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    throw InputError("PETSc refused the pressure solver's options (" +
                     std::string(text ? text : "") + "); they come from " + sources);
  };
  check_option(KSPSetFromOptions(ksp_.get()));
  check(KSPSetInitialGuessNonzero(ksp_.get(), PETSC_TRUE), "KSPSetInitialGuessNonzero");
  check_option(KSPSetUp(ksp_.get()));
  // An option no solver object read is a typo (-ksp_rtoll) that would otherwise pass unseen.
  PetscInt left = 0;
  char** names = nullptr;
  char** values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &left, &names, &values) == 0 && left > 0) {
    std::string unused;
    for (PetscInt n = 0; n < left; ++n) {
      const std::string name = names[n][0] == '-' ? names[n] + 1 : names[n];
      // Viewers and monitors are read during the solves, after this check.
      const bool read_later = name.find("view") != std::string::npos ||
                              name.find("monitor") != std::string::npos ||
                              name.find("converged_reason") != std::string::npos ||
                              name.rfind("log", 0) == 0 || name.rfind("options_", 0) == 0;
      if (!read_later) unused += (unused.empty() ? "-" : ", -") + name;
    }
    PetscOptionsLeftRestore(nullptr, &left, &names, &values);
    if (!unused.empty())
      throw InputError("PETSc options not used by the pressure solver: " + unused +
                       "; they come from " + sources);
  }
}

void PetscPoissonSolver::solve(const Field3& rhs, Field3& phi) {
  const int nx = grid_.nx, ny = grid_.ny;
  PetscScalar* b = nullptr;
  PetscScalar* x = nullptr;
  check(VecGetArray(rhs_.get(), &b), "VecGetArray");
  check(VecGetArray(solution_.get(), &x), "VecGetArray");
  std::size_t n = 0;
  for (int k = 0; k < grid_.nz_local; ++k)
    for (int j = 0; j < ny; ++j) {
      const double vol = grid_.cell_volume(j);
      for (int i = 0; i < nx; ++i, ++n) {
        b[n] = -vol * rhs(i, j, k);
        x[n] = phi(i, j, k);
      }
    }
  check(VecRestoreArray(rhs_.get(), &b), "VecRestoreArray");
  check(VecRestoreArray(solution_.get(), &x), "VecRestoreArray");
  check(MatNullSpaceRemove(null_space_.get(), rhs_.get()), "MatNullSpaceRemove");
  check(KSPSolve(ksp_.get(), rhs_.get(), solution_.get()), "KSPSolve");
  KSPConvergedReason reason{};
  KSPGetConvergedReason(ksp_.get(), &reason);
  if (reason < 0)
    throw NumericalError("PETSc pressure solve diverged (KSPConvergedReason " +
                         std::to_string(static_cast<int>(reason)) + ")");
  PetscInt its = 0;
  KSPGetIterationNumber(ksp_.get(), &its);
  iterations_ = static_cast<int>(its);
  const PetscScalar* xs = nullptr;
  check(VecGetArrayRead(solution_.get(), &xs), "VecGetArrayRead");
  n = 0;
  for (int k = 0; k < grid_.nz_local; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        phi(i, j, k) = xs[n++];
  check(VecRestoreArrayRead(solution_.get(), &xs), "VecRestoreArrayRead");
}

} // namespace salto
