#include "particles/layer_statistics.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "particles/grain_flight.hpp"

namespace salto {

void LayerStatistics::sample(const std::vector<std::array<double, 10>>& rows) {
  ++samples_;
  std::array<std::vector<const std::array<double, 10>*>, kBins> bins;
  for (const auto& r : rows) {
    const double above = r[2] - kContactLevel; // centre height over its resting level, d
    // A grain in flight: its spin, in u*/d (the thesis's omega d/u*).
    if (above > 1e-6) {
      ++airborne_;
      for (int c = 0; c < 3; ++c)
        spin_component_sum_[c] += std::abs(r[7 + c]);
      spin_sum_ += std::sqrt(r[7] * r[7] + r[8] * r[8] + r[9] * r[9]);
    }
    const int b = static_cast<int>(std::floor(above / kBin));
    if (b >= 0 && b < kBins) bins[b].push_back(&r);
  }
  for (int b = 0; b < kBins; ++b) {
    const auto& in = bins[b];
    grains_[b] += static_cast<double>(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
      for (std::size_t k = 1; k <= kPartners && i + k < in.size(); ++k) {
        const auto &p = *in[i], &q = *in[i + k];
        const double du = p[4] - q[4], dv = p[5] - q[5], dw = p[6] - q[6];
        vrel_sum_[b] += std::sqrt(du * du + dv * dv + dw * dw);
        pairs_[b] += 1.0;
      }
  }
}

void LayerStatistics::write(toml::table& out) const {
  const double nan = std::nan("");
  const double n = static_cast<double>(airborne_);
  const char* names[3] = {"spin_x_abs_mean", "spin_y_abs_mean", "spin_z_abs_mean"};
  for (int c = 0; c < 3; ++c)
    out[names[c]] = airborne_ > 0 ? spin_component_sum_[c] / n : nan; // u*/d
  out["spin_abs_mean"] = airborne_ > 0 ? spin_sum_ / n : nan;
  toml::array height, grains, vrel;
  for (int b = 0; b < kBins; ++b) {
    height.push_back(kContactLevel + (b + 0.5) * kBin);
    grains.push_back(samples_ > 0 ? grains_[b] / static_cast<double>(samples_) : nan);
    vrel.push_back(pairs_[b] > 0 ? vrel_sum_[b] / pairs_[b] : nan);
  }
  toml::table layer;
  layer["centre_height"] = height; // d above the crests
  layer["grains"] = grains;        // mean number of grain centres in the bin
  layer["bin_height"] = kBin;
  layer["vrel_mean"] = vrel; // mean |v_a - v_b| of pairs in the bin, u*
  layer["samples"] = samples_;
  out["layer"] = layer;
}

} // namespace salto

namespace salto {

std::vector<double> LayerStatistics::raw() const {
  std::vector<double> r = {static_cast<double>(samples_), static_cast<double>(airborne_),
                           spin_sum_};
  r.insert(r.end(), spin_component_sum_.begin(), spin_component_sum_.end());
  for (const auto* bins : {&grains_, &vrel_sum_, &pairs_})
    r.insert(r.end(), bins->begin(), bins->end());
  return r;
}

void LayerStatistics::set_raw(const std::vector<double>& r) {
  if (r.size() != 6 + 3 * kBins || r[0] < 0.0 || r[1] < 0.0)
    throw InputError("the layer statistics record is not one (a corrupt file)");
  samples_ = static_cast<long long>(r[0]);
  airborne_ = static_cast<long long>(r[1]);
  spin_sum_ = r[2];
  std::copy(r.begin() + 3, r.begin() + 6, spin_component_sum_.begin());
  std::size_t at = 6;
  for (auto* bins : {&grains_, &vrel_sum_, &pairs_}) {
    std::copy(r.begin() + static_cast<std::ptrdiff_t>(at),
              r.begin() + static_cast<std::ptrdiff_t>(at + kBins), bins->begin());
    at += kBins;
  }
}

} // namespace salto
