#include "flow/xz_discretisation.hpp"

#include "flow/fd2_discretisation.hpp"
#include "flow/fourier_discretisation.hpp"

namespace salto {

std::unique_ptr<XzDiscretisation> make_xz_discretisation(const ChannelGrid& g,
                                                         const XzChoice& choice, MPI_Comm comm,
                                                         PhaseTimers& timers) {
  if (choice.scheme == XzScheme::Fd2)
    return std::make_unique<Fd2Discretisation>(
        g, make_pressure_solver(choice.pressure_solver, g, comm, choice.petsc_options), comm,
        timers);
  return std::make_unique<FourierDiscretisation>(g, choice.scheme, choice.sgs, comm, timers);
}

} // namespace salto
