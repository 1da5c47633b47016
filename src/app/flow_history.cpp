#include "app/flow_history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "core/run_clock.hpp"

namespace salto {

FlowHistory::FlowHistory(const std::filesystem::path& file, long long interval,
                         std::int64_t continue_at, bool is_root)
    : interval_(interval), path_(file.string()) {
  if (interval_ <= 0 || !is_root) return;
  std::error_code ec;
  const auto have = std::filesystem::file_size(file, ec);
  const bool fresh = continue_at <= 0 || ec || have < static_cast<std::uintmax_t>(continue_at);
  if (!fresh) std::filesystem::resize_file(file, static_cast<std::uintmax_t>(continue_at));
  out_.open(file, fresh ? std::ios::trunc : std::ios::app);
  if (!out_) throw OutputError(path_ + ": cannot open the file (" + system_reason() + ")");
  if (fresh) out_ << "t,step,dt,cfl,u_bulk_plus,re_tau_wall,dpdx_drive\n";
}

void FlowHistory::record(const ChannelFlow& flow) {
  if (!RunClock::due(flow.state().step, interval_)) return;
  const double u_bulk = flow.bulk_velocity(); // collective
  const double tau_w = flow.wall_shear();     // collective
  if (!out_.is_open()) return;
  char row[160];
  std::snprintf(row, sizeof row, "%.6f,%lld,%.6e,%.4f,%.6f,%.4f,%.6f\n", flow.state().time,
                flow.state().step, flow.last_dt(), flow.last_cfl(), u_bulk,
                flow.params().re_tau * std::sqrt(std::max(tau_w, 0.0)), flow.state().dpdx_drive);
  out_ << row << std::flush;
  if (!out_) throw OutputError(path_ + ": cannot append a row (" + system_reason() + ")");
}

std::int64_t FlowHistory::bytes() {
  return out_.is_open() ? static_cast<std::int64_t>(out_.tellp()) : 0;
}

} // namespace salto
