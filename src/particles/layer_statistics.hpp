#pragma once
// What the saltation layer looks like, sampled over the run: the grains'
// spin (the spanwise omega_z drives the Magnus lift; thesis Fig. 4-2d names
// the y axis, vertical in salto's axes, and omega_z, so all are kept) and,
// by height above the crests, how many grains there are and how fast pairs
// of them move relative to each other. The kinetic-theory collision rate
// (n g0 pi d^2 <|v_rel|>, tools/thesis_report.py) is built from the profile,
// as an independent check of the collision search's counts.
#include <array>
#include <cstdint>
#include <toml.hpp>
#include <vector>

namespace salto {

class LayerStatistics {
public:
  // Heights of grain centres 0.5 d (on the crests) up to 0.5 + kBins * kBin d.
  static constexpr int kBins = 24;
  static constexpr double kBin = 0.25; // d
  // Pairs per grain for the relative speed: each grain with the next few of
  // its height bin (in id order, so the pairs do not depend on the ranks).
  static constexpr int kPartners = 8;

  // rows: every grain's (id, x, y, z, u, v, w, ox, oy, oz), ordered by id.
  void sample(const std::vector<std::array<double, 10>>& rows);
  // Into summary.json's particles table: spin means, and the layer profile.
  void write(toml::table& out) const;
  // The sums as one flat record (for checkpoints), and back (InputError if
  // the record is not one).
  [[nodiscard]] std::vector<double> raw() const;
  void set_raw(const std::vector<double>& record);

private:
  long long samples_ = 0, airborne_ = 0;
  std::array<double, 3> spin_component_sum_{}; // |omega_x|, |omega_y|, |omega_z|
  double spin_sum_ = 0.0;
  std::array<double, kBins> grains_{}, vrel_sum_{}, pairs_{};
};

} // namespace salto
