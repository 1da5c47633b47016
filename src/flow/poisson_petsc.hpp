#pragma once
// Iterative Poisson solver: the same 7-point operator L assembled on a PETSc
// DMDA with the flow's z-slab ownership, solved with KSP (CG + GAMG unless the
// options say otherwise) and the constant null space attached.
#include <petscdmda.h>
#include <petscksp.h>

#include <string>

#include "flow/pressure_solver.hpp"

namespace salto {

// Owns one PETSc object and destroys it with the matching XxxDestroy.
template <class T, PetscErrorCode (*Destroy)(T*)> class PetscHandle {
public:
  PetscHandle() = default;
  ~PetscHandle() {
    if (obj_) Destroy(&obj_);
  }
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;
  T* out() { return &obj_; }
  T get() const { return obj_; }

private:
  T obj_ = nullptr;
};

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

private:
  const ChannelGrid& grid_;
  PetscHandle<DM, DMDestroy> da_;
  PetscHandle<Mat, MatDestroy> matrix_;
  PetscHandle<Vec, VecDestroy> rhs_, solution_;
  PetscHandle<KSP, KSPDestroy> ksp_;
  PetscHandle<MatNullSpace, MatNullSpaceDestroy> null_space_;
  int iterations_ = 0;
};

} // namespace salto
