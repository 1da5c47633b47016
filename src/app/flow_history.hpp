#pragma once
// The LES's time history, one row every few steps, for judging when the flow
// is statistically steady: bulk velocity and the friction Reynolds number the
// walls' shear gives (Re_tau measured = Re_tau nominal * sqrt(tau_w / rho u_tau^2)).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "flow/channel_flow.hpp"

namespace salto {

class FlowHistory {
public:
  // A run that continues from a checkpoint cuts history.csv back to the
  // `continue_at` bytes it had then and appends (0: a fresh file).
  FlowHistory(const std::filesystem::path& file, long long interval, std::int64_t continue_at,
              bool is_root);
  // Collective: every rank calls it each step; writes on the root when due.
  void record(const ChannelFlow& flow);
  // The file's length so far (the root's; 0 elsewhere or without a history).
  [[nodiscard]] std::int64_t bytes();

private:
  long long interval_;
  std::string path_;
  std::ofstream out_;
};

} // namespace salto
