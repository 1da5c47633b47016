#pragma once
// Saltation jumps, impact to impact: height H (highest centre position above
// the contact level y = 1/2, i.e. the grain bottom above the bed crests),
// length L, mean streamwise velocity and duration, all in d and u* units.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace salto {

struct Jump {
  std::uint64_t id;
  double start_time, height, length, mean_u, duration;
  std::int64_t index; // 0 for the particle's first jump
};

// Mean and sample standard deviation; NaN (null in summary.json) where there
// are no samples (and for the deviation of one), never a fake 0.
struct MeanStd {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std = std::numeric_limits<double>::quiet_NaN();
  long long count = 0;
};
MeanStd mean_std(const std::vector<double>& values);

struct JumpSummary {
  MeanStd height, length, mean_u, duration;
  long long jumps = 0; // counted after the discarded first jumps
};

// Jumps of every particle, gathered on the root, with the first `discard`
// jumps of each particle left out.
JumpSummary summarise_jumps(const std::vector<Jump>& jumps, long long discard);
void write_jumps_csv(const std::string& path, const std::vector<Jump>& jumps);

} // namespace salto
