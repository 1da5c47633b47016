#pragma once
// Iterative Poisson solver: the same 7-point operator L assembled in PETSc
// with the flow's z-slab ownership (rows y fastest), solved with KSP and the
// constant null space attached. Unless the options say otherwise: CG
// preconditioned by the x-z geometric multigrid of pressure_multigrid.hpp,
// converged when the residual, the divergence the projection leaves times the
// cell volume, is ksp_rtol times the divergence it started from.
#include <petscksp.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flow/petsc_handle.hpp"
#include "flow/pressure_multigrid.hpp"
#include "flow/pressure_solver.hpp"
#include "flow/pressure_stencil.hpp"
#include "flow/pressure_transfer.hpp"

namespace salto {

// PETSc options given on salto's command line (e.g. -ksp_monitor), applied after
// the case file's flow.pressure.petsc_options.
std::string& command_line_petsc_options();

// Calls PetscInitialize for the lifetime of the object unless PETSc already runs.
class PetscSession {
public:
  PetscSession();
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

private:
  bool owns_ = false;
};

class PetscPoissonSolver final : public PressureSolver {
public:
  PetscPoissonSolver(const ChannelGrid& grid, MPI_Comm comm, const std::string& options);
  void solve(const Field3& rhs, Field3& phi) override;
  [[nodiscard]] std::string name() const override { return "petsc"; }
  [[nodiscard]] int last_iterations() const override { return iterations_; }
  void set_projection_slot(int slot) override { slot_ = slot; }

  // The context of a PCSHELL that applies one zebra sweep of the finest level.
  struct ZebraSweep {
    PressureStencil* stencil;
    bool red_first;
  };

private:
  void set_up_multigrid(MPI_Comm comm);
  // The case's, $PETSC_OPTIONS' and the command line's options, applied and
  // checked: a bad one, or one no solver object read, is an InputError.
  void configure_from_options(const std::string& options);
  void warm_start();
  void remember_solution();
  struct MatrixFreeLevel;
  // The down and up smoothers of multigrid level `level` (PETSc's numbering),
  // operator a, preconditioning matrix pa: the zebra sweeps of `zebra`, or
  // block Jacobi with ILU(0) where it is null.
  void set_up_smoothers(PC pc, int level, Mat a, Mat pa, MatrixFreeLevel* zebra);
  std::unique_ptr<MatrixFreeLevel> matrix_free_level(const PressureLevel& level, MPI_Comm comm);
  PetscHandle<Mat, MatDestroy> transfer(const PressureLevel& fine, const PressureLevel& coarse,
                                        MPI_Comm comm);
  PetscHandle<Mat, MatDestroy> stencil_shell(PressureStencil& stencil, const PressureLevel& level,
                                             MPI_Comm comm);

  // The last solutions of one projection slot, newest first (see set_projection_slot).
  struct SlotHistory {
    std::array<PetscHandle<Vec, VecDestroy>, 3> past;
    int stored = 0;
  };

  const ChannelGrid& grid_;
  std::vector<PressureLevel> levels_;
  PetscHandle<Mat, MatDestroy> matrix_; // assembled, for the preconditioners
  // Levels multiplied (MATSHELL) and smoothed (PCSHELL zebra sweeps) matrix-free,
  // finest first, null where a level is assembled. Declared before the solver
  // objects that use them, so they outlive them.
  struct MatrixFreeLevel {
    std::unique_ptr<PressureStencil> stencil;
    PetscHandle<Mat, MatDestroy> shell;
    std::array<ZebraSweep, 2> sweeps{};
  };
  std::vector<std::unique_ptr<MatrixFreeLevel>> matrix_free_;
  std::vector<std::unique_ptr<PressureTransfer>> transfers_; // the matrix-free ones
  PetscHandle<Mat, MatDestroy> krylov_matrix_;               // the finest stencil's MATSHELL for CG
  std::vector<PetscHandle<Mat, MatDestroy>> coarse_matrices_, interpolations_;
  PetscHandle<Vec, VecDestroy> rhs_, solution_;
  PetscHandle<KSP, KSPDestroy> ksp_;
  PetscHandle<MatNullSpace, MatNullSpaceDestroy> null_space_;
  int iterations_ = 0;
  int slot_ = -1;
  std::vector<SlotHistory> history_ = std::vector<SlotHistory>(4);
};

} // namespace salto
