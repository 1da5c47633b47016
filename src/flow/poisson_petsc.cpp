#include "flow/poisson_petsc.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "flow/pressure_transfer.hpp"

namespace salto {

void petsc_check(PetscErrorCode code, const char* what) {
  if (code != 0) throw std::runtime_error(std::string("PETSc failed in ") + what);
}

namespace {
const auto check = petsc_check;
} // namespace

namespace {
// Runs work(in, out) on the local arrays of a vector read and one written:
// the body of every matrix-free callback below.
template <class Work> PetscErrorCode with_arrays(Vec in, Vec out, Work work) {
  const PetscScalar* read = nullptr;
  PetscScalar* written = nullptr;
  PetscCall(VecGetArrayRead(in, &read));
  PetscCall(VecGetArray(out, &written));
  work(read, written);
  PetscCall(VecRestoreArray(out, &written));
  PetscCall(VecRestoreArrayRead(in, &read));
  return 0;
}

const PetscPoissonSolver::ZebraSweep* sweep_of(PC pc) {
  void* context = nullptr;
  PCShellGetContext(pc, &context);
  return static_cast<const PetscPoissonSolver::ZebraSweep*>(context);
}

template <class T> T* shell_context(Mat m) {
  void* context = nullptr;
  MatShellGetContext(m, &context);
  return static_cast<T*>(context);
}
} // namespace

// The PCSHELL application of one zebra sweep; the context is a ZebraSweep.
extern "C" PetscErrorCode salto_apply_zebra_sweep(PC pc, Vec r, Vec z) {
  const auto* sweep = sweep_of(pc);
  return with_arrays(r, z, [&](const double* rr, double* zz) {
    sweep->stencil->zebra_sweep(rr, zz, sweep->red_first);
  });
}

// The PCSHELL Richardson sweeps of the zebra from the current x (the
// smoother coming up the V-cycle): line Gauss-Seidel in place, no residual.
extern "C" PetscErrorCode salto_zebra_richardson(PC pc, Vec b, Vec x, Vec /*work*/,
                                                 PetscReal /*rtol*/, PetscReal /*abstol*/,
                                                 PetscReal /*dtol*/, PetscInt sweeps,
                                                 PetscBool guess_zero, PetscInt* done,
                                                 PCRichardsonConvergedReason* reason) {
  const auto* sweep = sweep_of(pc);
  PetscCall(with_arrays(b, x, [&](const double* bb, double* xx) {
    for (PetscInt n = 0; n < sweeps; ++n) {
      if (n == 0 && guess_zero)
        sweep->stencil->zebra_sweep(bb, xx, sweep->red_first);
      else
        sweep->stencil->zebra_sweep_from(bb, xx, sweep->red_first);
    }
  }));
  *done = sweeps;
  *reason = PCRICHARDSON_CONVERGED_ITS;
  return 0;
}

// The MATSHELL products of a matrix-free transfer; the context is a PressureTransfer.
extern "C" PetscErrorCode salto_interpolate_add(Mat p, Vec coarse, Vec fine_in, Vec fine_out) {
  if (fine_in != fine_out) PetscCall(VecCopy(fine_in, fine_out));
  return with_arrays(coarse, fine_out, [&](const double* c, double* f) {
    shell_context<PressureTransfer>(p)->interpolate_add(c, f);
  });
}

extern "C" PetscErrorCode salto_interpolate(Mat p, Vec coarse, Vec fine) {
  PetscCall(VecSet(fine, 0.0));
  return salto_interpolate_add(p, coarse, fine, fine);
}

extern "C" PetscErrorCode salto_restrict(Mat p, Vec fine, Vec coarse) {
  return with_arrays(fine, coarse, [&](const double* f, double* c) {
    shell_context<PressureTransfer>(p)->restrict_to(f, c);
  });
}

extern "C" PetscErrorCode salto_restrict_add(Mat p, Vec fine, Vec coarse_in, Vec coarse_out) {
  Vec restricted = nullptr;
  PetscCall(VecDuplicate(coarse_out, &restricted));
  PetscCall(salto_restrict(p, fine, restricted));
  PetscCall(VecWAXPY(coarse_out, 1.0, restricted, coarse_in));
  PetscCall(VecDestroy(&restricted));
  return 0;
}

// The MATSHELL product with a matrix-free level operator; the context is a PressureStencil.
extern "C" PetscErrorCode salto_multiply_stencil(Mat a, Vec x, Vec y) {
  return with_arrays(x, y, [&](const double* xx, double* yy) {
    shell_context<PressureStencil>(a)->multiply(xx, yy);
  });
}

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
  levels_ = pressure_levels(grid);
  matrix_ = assemble_pressure_operator(grid, levels_[0], comm, false);
  check(MatCreateVecs(matrix_.get(), solution_.out(), rhs_.out()), "MatCreateVecs");
  // The Krylov method and the finest level multiply matrix-free; the
  // assembled matrix stays for what preconditioners build from it.
  // The Krylov method's copy carries the null space; the multigrid level's
  // does not (PETSc then lets the zebra sweep in place, residual-free).
  matrix_free_.push_back(matrix_free_level(levels_[0], comm));
  krylov_matrix_ = stencil_shell(*matrix_free_[0]->stencil, levels_[0], comm);
  const Mat fine_shell = krylov_matrix_.get();
  check(MatNullSpaceCreate(comm, PETSC_TRUE, 0, nullptr, null_space_.out()), "MatNullSpaceCreate");
  check(MatSetNullSpace(matrix_.get(), null_space_.get()), "MatSetNullSpace");
  check(MatSetNullSpace(fine_shell, null_space_.get()), "MatSetNullSpace");

  check(KSPCreate(comm, ksp_.out()), "KSPCreate");
  check(KSPSetOperators(ksp_.get(), fine_shell, matrix_.get()), "KSPSetOperators");
  check(KSPSetType(ksp_.get(), KSPCG), "KSPSetType");
  set_up_multigrid(comm);
  check(KSPSetTolerances(ksp_.get(), 1e-12, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  configure_from_options(options);
}

namespace {

// An option no solver object read is a typo (-ksp_rtoll) that would otherwise pass unseen.
void refuse_unused_options(const std::string& sources) {
  PetscInt left = 0;
  char** names = nullptr;
  char** values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &left, &names, &values) != 0 || left == 0) return;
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

} // namespace

void PetscPoissonSolver::configure_from_options(const std::string& options) {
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
  // The residual is vol * (divergence left); measured unpreconditioned, rtol is
  // the fraction of the divergence before the projection that stays after it.
  // CG supports that norm; other methods keep their own unless told.
  KSPType type = nullptr;
  PetscBool norm_given = PETSC_FALSE, is_cg = PETSC_FALSE;
  check(KSPGetType(ksp_.get(), &type), "KSPGetType");
  check(PetscStrcmp(type, KSPCG, &is_cg), "PetscStrcmp");
  check(PetscOptionsHasName(nullptr, nullptr, "-ksp_norm_type", &norm_given),
        "PetscOptionsHasName");
  if (is_cg && !norm_given)
    check(KSPSetNormType(ksp_.get(), KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  check(KSPSetInitialGuessNonzero(ksp_.get(), PETSC_TRUE), "KSPSetInitialGuessNonzero");
  check_option(KSPSetUp(ksp_.get()));
  refuse_unused_options(sources);
}

void PetscPoissonSolver::set_up_multigrid(MPI_Comm comm) {
  PC pc = nullptr;
  check(KSPGetPC(ksp_.get(), &pc), "KSPGetPC");
  const int count = static_cast<int>(levels_.size());
  if (count < 2) {
    check(PCSetType(pc, PCGAMG), "PCSetType"); // nothing to coarsen
    return;
  }
  check(PCSetType(pc, PCMG), "PCSetType");
  check(PCMGSetLevels(pc, count, nullptr), "PCMGSetLevels");
  check(PCMGSetType(pc, PC_MG_MULTIPLICATIVE), "PCMGSetType");
  check(PCMGSetCycleType(pc, PC_MG_CYCLE_V), "PCMGSetCycleType");
  // PETSc numbers levels coarsest first; levels_ runs finest first. A level
  // whose x-z colouring closes is multiplied and smoothed matrix-free (zebra
  // y-line Gauss-Seidel); the others are assembled and smoothed by ILU(0),
  // block Jacobi over the ranks (with rows y fastest it too is exact along
  // each y line, the strong direction).
  coarse_matrices_.resize(count);
  for (int l = 1; l < count; ++l) {
    const bool coarsest = l == count - 1;
    interpolations_.push_back(transfer(levels_[l - 1], levels_[l], comm));
    check(PCMGSetInterpolation(pc, count - l, interpolations_.back().get()),
          "PCMGSetInterpolation");
    const bool zebra = !coarsest && PressureStencil::zebra_applies(levels_[l], grid_.nranks);
    matrix_free_.push_back(zebra ? matrix_free_level(levels_[l], comm) : nullptr);
    if (!zebra) coarse_matrices_[l] = assemble_pressure_operator(grid_, levels_[l], comm, coarsest);
  }
  for (int l = 0; l < count; ++l) {
    const int level = count - 1 - l;
    MatrixFreeLevel* free = matrix_free_[l].get();
    const Mat a = free ? free->shell.get() : coarse_matrices_[l].get();
    const bool zebra_level = free && PressureStencil::zebra_applies(levels_[l], grid_.nranks);
    // A zebra level's preconditioning matrix is its own MATSHELL: PETSc sweeps
    // in place only when that matrix has no null space attached (the assembled
    // one has, for the preconditioners that are built from it).
    const Mat pa = l == 0 && !zebra_level ? matrix_.get() : a;
    if (l == count - 1) {
      // The coarsest level is small and pinned (nonsingular): a direct solve.
      KSP coarse = nullptr;
      check(PCMGGetCoarseSolve(pc, &coarse), "PCMGGetCoarseSolve");
      check(KSPSetOperators(coarse, a, a), "KSPSetOperators");
      check(KSPSetType(coarse, KSPPREONLY), "KSPSetType");
      PC coarse_pc = nullptr;
      check(KSPGetPC(coarse, &coarse_pc), "KSPGetPC");
      check(PCSetType(coarse_pc, grid_.nranks > 1 ? PCREDUNDANT : PCLU), "PCSetType");
      continue;
    }
    set_up_smoothers(pc, level, a, pa, zebra_level ? free : nullptr);
  }
}

void PetscPoissonSolver::set_up_smoothers(PC pc, int level, Mat a, Mat pa, MatrixFreeLevel* zebra) {
  // Going down the error starts at zero, so one application is the whole
  // sweep; coming up, one Richardson sweep from the interpolated
  // correction (the zebra's in place, without forming the residual). The
  // zebra goes red first down and black first up, its transpose, so the
  // V-cycle stays symmetric for CG.
  KSP down = nullptr, up = nullptr;
  check(PCMGGetSmootherDown(pc, level, &down), "PCMGGetSmootherDown");
  check(PCMGGetSmootherUp(pc, level, &up), "PCMGGetSmootherUp");
  for (KSP smoother : {down, up}) {
    check(KSPSetOperators(smoother, a, pa), "KSPSetOperators");
    check(KSPSetType(smoother, smoother == down ? KSPPREONLY : KSPRICHARDSON), "KSPSetType");
    check(KSPSetTolerances(smoother, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT, 1),
          "KSPSetTolerances");
    PC level_pc = nullptr;
    check(KSPGetPC(smoother, &level_pc), "KSPGetPC");
    if (zebra) {
      check(PCSetType(level_pc, PCSHELL), "PCSetType");
      check(PCShellSetContext(level_pc, &zebra->sweeps[smoother == down ? 0 : 1]),
            "PCShellSetContext");
      check(PCShellSetApply(level_pc, salto_apply_zebra_sweep), "PCShellSetApply");
      check(PCShellSetApplyRichardson(level_pc, salto_zebra_richardson),
            "PCShellSetApplyRichardson");
      check(PCShellSetName(level_pc, "zebra y-line Gauss-Seidel"), "PCShellSetName");
    } else {
      check(PCSetType(level_pc, PCBJACOBI), "PCSetType");
    }
  }
}

// Matrix-free where both levels qualify (ratios 1-2, aligned planes, every
// rank owning a plane of both), the assembled matrix elsewhere.
PetscHandle<Mat, MatDestroy> PetscPoissonSolver::transfer(const PressureLevel& fine,
                                                          const PressureLevel& coarse,
                                                          MPI_Comm comm) {
  if (!PressureTransfer::applies(coarse) || coarse.nz < grid_.nranks || fine.nz < grid_.nranks)
    return assemble_interpolation(grid_, fine, coarse, comm);
  transfers_.push_back(std::make_unique<PressureTransfer>(grid_, fine, coarse, comm));
  const PetscInt rows = static_cast<PetscInt>(fine.nx) * grid_.ny * fine.nz_local;
  const PetscInt cols = static_cast<PetscInt>(coarse.nx) * grid_.ny * coarse.nz_local;
  PetscHandle<Mat, MatDestroy> p;
  check(MatCreateShell(comm, rows, cols, PETSC_DETERMINE, PETSC_DETERMINE, transfers_.back().get(),
                       p.out()),
        "MatCreateShell");
  auto op = [&](MatOperation what, auto* fn) {
    check(MatShellSetOperation(p.get(), what, reinterpret_cast<void (*)(void)>(fn)),
          "MatShellSetOperation");
  };
  op(MATOP_MULT, salto_interpolate);
  op(MATOP_MULT_ADD, salto_interpolate_add);
  op(MATOP_MULT_TRANSPOSE, salto_restrict);
  op(MATOP_MULT_TRANSPOSE_ADD, salto_restrict_add);
  return p;
}

std::unique_ptr<PetscPoissonSolver::MatrixFreeLevel>
PetscPoissonSolver::matrix_free_level(const PressureLevel& level, MPI_Comm comm) {
  auto free = std::make_unique<MatrixFreeLevel>();
  free->stencil = std::make_unique<PressureStencil>(grid_, level, comm);
  free->sweeps = {ZebraSweep{free->stencil.get(), true}, ZebraSweep{free->stencil.get(), false}};
  free->shell = stencil_shell(*free->stencil, level, comm);
  return free;
}

PetscHandle<Mat, MatDestroy> PetscPoissonSolver::stencil_shell(PressureStencil& stencil,
                                                               const PressureLevel& level,
                                                               MPI_Comm comm) {
  const PetscInt rows = static_cast<PetscInt>(level.nx) * grid_.ny * level.nz_local;
  const PetscInt total = static_cast<PetscInt>(level.nx) * grid_.ny * level.nz;
  PetscHandle<Mat, MatDestroy> shell;
  check(MatCreateShell(comm, rows, rows, total, total, &stencil, shell.out()), "MatCreateShell");
  check(MatShellSetOperation(shell.get(), MATOP_MULT,
                             reinterpret_cast<void (*)(void)>(salto_multiply_stencil)),
        "MatShellSetOperation");
  return shell;
}

void PetscPoissonSolver::warm_start() {
  if (slot_ < 0 || slot_ >= static_cast<int>(history_.size())) return;
  const SlotHistory& h = history_[slot_];
  // The same projection of the last three steps extrapolated to this step
  // (quadratic; linear with two, a copy with one): the substeps' pressures
  // differ more from each other than from one step to the next. Thesis grid:
  // initial residual 2.7 % of the right-hand side, 5.5 % linear, 15-30 % from
  // the previous substep's pressure.
  const int used = h.stored;
  if (used == 0) return; // the caller's guess (the last projection's pressure)
  check(VecCopy(h.past[0].get(), solution_.get()), "VecCopy");
  if (used == 2) check(VecAXPBY(solution_.get(), -1.0, 2.0, h.past[1].get()), "VecAXPBY");
  if (used == 3) {
    check(VecAXPBYPCZ(solution_.get(), -3.0, 1.0, 3.0, h.past[1].get(), h.past[2].get()),
          "VecAXPBYPCZ");
  }
}

void PetscPoissonSolver::remember_solution() {
  if (slot_ < 0 || slot_ >= static_cast<int>(history_.size())) return;
  SlotHistory& h = history_[slot_];
  if (!h.past[0].get())
    for (auto& v : h.past)
      check(VecDuplicate(solution_.get(), v.out()), "VecDuplicate");
  std::rotate(h.past.begin(), h.past.end() - 1, h.past.end()); // the oldest becomes [0]
  check(VecCopy(solution_.get(), h.past[0].get()), "VecCopy");
  h.stored = std::min(h.stored + 1, static_cast<int>(h.past.size()));
}

void PetscPoissonSolver::solve(const Field3& rhs, Field3& phi) {
  const int nx = grid_.nx, ny = grid_.ny;
  PetscScalar* b = nullptr;
  PetscScalar* x = nullptr;
  check(VecGetArray(rhs_.get(), &b), "VecGetArray");
  check(VecGetArray(solution_.get(), &x), "VecGetArray");
  // PETSc's rows run y fastest (see pressure_multigrid.hpp), the fields x fastest.
  for (int k = 0; k < grid_.nz_local; ++k)
    for (int j = 0; j < ny; ++j) {
      const double vol = grid_.cell_volume(j);
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = (static_cast<std::size_t>(k) * nx + i) * ny + j;
        b[n] = -vol * rhs(i, j, k);
        x[n] = phi(i, j, k);
      }
    }
  check(VecRestoreArray(rhs_.get(), &b), "VecRestoreArray");
  check(VecRestoreArray(solution_.get(), &x), "VecRestoreArray");
  check(MatNullSpaceRemove(null_space_.get(), rhs_.get()), "MatNullSpaceRemove");
  warm_start();
  check(KSPSolve(ksp_.get(), rhs_.get(), solution_.get()), "KSPSolve");
  KSPConvergedReason reason{};
  KSPGetConvergedReason(ksp_.get(), &reason);
  if (reason < 0)
    throw NumericalError("PETSc pressure solve diverged (KSPConvergedReason " +
                         std::to_string(static_cast<int>(reason)) + ")");
  remember_solution();
  PetscInt its = 0;
  KSPGetIterationNumber(ksp_.get(), &its);
  iterations_ = static_cast<int>(its);
  const PetscScalar* xs = nullptr;
  check(VecGetArrayRead(solution_.get(), &xs), "VecGetArrayRead");
  for (int k = 0; k < grid_.nz_local; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        phi(i, j, k) = xs[(static_cast<std::size_t>(k) * nx + i) * ny + j];
  check(VecRestoreArrayRead(solution_.get(), &xs), "VecRestoreArrayRead");
}

} // namespace salto
