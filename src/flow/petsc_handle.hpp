#pragma once
// RAII ownership of PETSc objects.
#include <petscsys.h>

namespace salto {

// Owns one PETSc object and destroys it with the matching XxxDestroy.
template <class T, PetscErrorCode (*Destroy)(T*)> class PetscHandle {
public:
  PetscHandle() = default;
  ~PetscHandle() {
    if (obj_) Destroy(&obj_);
  }
  PetscHandle(PetscHandle&& other) noexcept : obj_(other.obj_) { other.obj_ = nullptr; }
  PetscHandle& operator=(PetscHandle&& other) noexcept {
    std::swap(obj_, other.obj_);
    return *this;
  }
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;
  T* out() { return &obj_; }
  T get() const { return obj_; }

private:
  T obj_ = nullptr;
};

// Throws std::runtime_error naming the call when PETSc returns an error.
void petsc_check(PetscErrorCode code, const char* what);

} // namespace salto
