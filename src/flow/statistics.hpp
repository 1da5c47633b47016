#pragma once
// Plane- and time-averaged channel statistics at cell centres, folded onto
// one half in wall units of the measured friction velocity.
#include <string>
#include <vector>

#include "flow/channel_flow.hpp"

namespace salto {

struct ProfileRow {
  double y_plus, u_plus, urms_plus, vrms_plus, wrms_plus, uv_plus, nut_over_nu;
};

struct FlowSummary {
  double re_tau = 0.0;      // from the averaged stress on the bed: wall shear + roughness layer
  double u_tau = 0.0;       // in units of the nominal u_tau, from that stress
  double re_tau_wall = 0.0; // from the averaged wall shear alone
  double u_bulk_plus = 0.0;
  double u_centre_plus = 0.0;
  long long samples = 0;
  double averaging_time = 0.0; // h/u_tau
};

class FlowStatistics {
public:
  explicit FlowStatistics(const ChannelGrid& g);
  void sample(const ChannelFlow& flow); // add one snapshot (collective)
  [[nodiscard]] long long samples() const { return samples_; }
  // Flow time of the first sample (h/u_tau; -1 before any).
  [[nodiscard]] double first_time() const { return samples_ > 0 ? last_time_ - window_ : -1.0; }
  void reset(); // forget every sample
  [[nodiscard]] std::vector<ProfileRow> folded_profiles(const ChannelFlow& flow) const;
  [[nodiscard]] FlowSummary summary(const ChannelFlow& flow) const;
  void write_csv(const std::string& path, const ChannelFlow& flow) const;

  // Raw accumulators, for checkpoints.
  std::vector<double>& raw() { return sums_; }
  long long& raw_samples() { return samples_; }
  double& raw_time_window() { return window_; }
  double& raw_last_time() { return last_time_; }
  double& raw_tau_sum() { return tau_sum_; }
  double& raw_layer_sum() { return layer_sum_; }

private:
  enum Q { U, V, W, P, UU, VV, WW, UV, NUT, Count };
  [[nodiscard]] double mean(Q q, int j) const {
    return sums_[q * ny_ + j] / static_cast<double>(samples_);
  }
  const ChannelGrid& g_;
  int ny_;
  std::vector<double>
      sums_;               // Count * ny plane sums (already divided by nx nz), summed over samples
  double tau_sum_ = 0.0;   // wall shear per wall, summed over samples
  double layer_sum_ = 0.0; // roughness-layer drag per wall, summed over samples
  long long samples_ = 0;
  double window_ = 0.0, last_time_ = -1.0;
};

} // namespace salto
