#include "flow/pressure_solver.hpp"

#include "core/errors.hpp"
#include "flow/poisson_fft.hpp"
#include "flow/poisson_petsc.hpp"

namespace salto {

std::unique_ptr<PressureSolver> make_pressure_solver(const std::string& kind,
                                                     const ChannelGrid& grid, MPI_Comm comm,
                                                     const std::string& petsc_options) {
  if (kind == "fft") return std::make_unique<FftPoissonSolver>(grid, comm);
  if (kind == "petsc") return std::make_unique<PetscPoissonSolver>(grid, comm, petsc_options);
  throw InputError("flow.pressure.solver: unknown solver '" + kind + "'; expected fft or petsc");
}

void apply_pressure_laplacian(const ChannelGrid& grid, const Field3& phi, Field3& out) {
  const double dx2 = 1.0 / (grid.dx * grid.dx), dz2 = 1.0 / (grid.dz * grid.dz);
  for (int k = 0; k < grid.nz_local; ++k)
    for (int j = 0; j < grid.ny; ++j) {
      const double south = j > 0 ? 1.0 / (grid.dyf(j) * grid.dyc(j)) : 0.0;
      const double north = j < grid.ny - 1 ? 1.0 / (grid.dyf(j + 1) * grid.dyc(j)) : 0.0;
      for (int i = 0; i < grid.nx; ++i) {
        const double c = phi(i, j, k);
        double v = dx2 * (phi(i + 1, j, k) - 2.0 * c + phi(i - 1, j, k)) +
                   dz2 * (phi(i, j, k + 1) - 2.0 * c + phi(i, j, k - 1));
        if (j > 0) v += south * (phi(i, j - 1, k) - c);
        if (j < grid.ny - 1) v += north * (phi(i, j + 1, k) - c);
        out(i, j, k) = v;
      }
    }
}

} // namespace salto
