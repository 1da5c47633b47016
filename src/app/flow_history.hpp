#pragma once
// The LES's time history, one row every few steps, for judging when the flow
// is statistically steady: bulk velocity and the friction Reynolds number the
// walls' shear gives (Re_tau measured = Re_tau nominal * sqrt(tau_w / rho u_tau^2)).
#include <filesystem>
#include <fstream>

#include "flow/channel_flow.hpp"

namespace salto {

class FlowHistory {
public:
  // Appends to an existing history.csv when the run continues from a checkpoint.
  FlowHistory(const std::filesystem::path& file, long long interval, bool append, bool is_root);
  // Collective: every rank calls it each step; writes on the root when due.
  void record(const ChannelFlow& flow);

private:
  long long interval_;
  std::ofstream out_;
};

} // namespace salto
