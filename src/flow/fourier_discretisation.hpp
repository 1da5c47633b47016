#pragma once
// The Fourier-diagonal x-z schemes (flow.scheme = "spectral", "compact6"):
// the velocity's x-z spectra once per step, the explicit terms as XzTerms
// forms them (products on the grid, derivatives in Fourier space), and the
// projection in Fourier space with the FFT Poisson solver of the scheme's
// wavenumbers (flow/xz_terms.hpp).
#include <optional>

#include "flow/poisson_fft.hpp"
#include "flow/xz_discretisation.hpp"
#include "flow/xz_terms.hpp"

namespace salto {

class FourierDiscretisation final : public XzDiscretisation {
public:
  FourierDiscretisation(const ChannelGrid& g, XzScheme scheme, bool sgs, MPI_Comm comm,
                        PhaseTimers& timers);

  [[nodiscard]] double diffusion_factor() const override;
  [[nodiscard]] double max_divergence(const FlowState& s) const override;
  const XzStrain* prepare_substep(int k, const FlowState& s, bool sgs) override;
  void explicit_substep(FlowState& s, const ExplicitTerms& terms, const RkUpdate& c,
                        const XzStrain* strain, MomentumRhs& n_prev) override;
  void project(double dt_k, int slot, FlowState& s, Field3& step_p) override;
  void shift_mean_u(double shift) override { terms_.shift_mean_u(shift); }
  [[nodiscard]] const PressureSolver& pressure_solver() const override { return *pressure_; }

private:
  const ChannelGrid& g_;
  PhaseTimers& timers_;
  std::unique_ptr<FftPoissonSolver> pressure_;
  mutable XzTerms terms_; // its transforms use work buffers, max_divergence's too
  std::optional<XzStrain> strain_;
  MomentumRhs n_; // this substep's N
};

} // namespace salto
