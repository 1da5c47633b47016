#pragma once
// The pressure Poisson problem L phi = rhs of the projection, with L = D G the
// discrete divergence of the discrete gradient on the staggered grid,
// homogeneous Neumann at the walls and periodic in x and z. phi is defined
// up to a constant. rhs and phi are cell-centred, interior of the local slab.
#include <mpi.h>

#include <memory>
#include <string>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace salto {

class PressureSolver {
public:
  virtual ~PressureSolver() = default;
  virtual void solve(const Field3& rhs, Field3& phi) = 0;
  [[nodiscard]] virtual std::string name() const = 0;
  // Krylov iterations of the last solve (0 for a direct solver).
  [[nodiscard]] virtual int last_iterations() const { return 0; }
  // Which projection of the step the next solve is: the RK substep 0-2, or 3
  // for the projection after the step. An iterative solver starts from that
  // projection's solutions of the last two steps; a direct one ignores it.
  virtual void set_projection_slot(int /*slot*/) {}
};

std::unique_ptr<PressureSolver> make_pressure_solver(const std::string& kind,
                                                     const ChannelGrid& grid, MPI_Comm comm,
                                                     const std::string& petsc_options);

// Applies L to phi (needs phi's x and z ghosts filled); used by tests and the
// PETSc assembly check.
void apply_pressure_laplacian(const ChannelGrid& grid, const Field3& phi, Field3& out);

} // namespace salto
