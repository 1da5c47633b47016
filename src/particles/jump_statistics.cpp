#include "particles/jump_statistics.hpp"
#include "core/atomic_file.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace salto {

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd out;
  out.count = static_cast<long long>(v.size());
  if (v.empty()) return out;
  double s = 0.0;
  for (double x : v)
    s += x;
  out.mean = s / static_cast<double>(v.size());
  double q = 0.0;
  for (double x : v)
    q += (x - out.mean) * (x - out.mean);
  if (v.size() > 1) out.std = std::sqrt(q / static_cast<double>(v.size() - 1));
  return out;
}

JumpSummary summarise_jumps(const std::vector<Jump>& jumps, long long discard) {
  std::vector<double> h, l, u, t;
  for (const auto& j : jumps) {
    if (j.index < discard) continue;
    h.push_back(j.height);
    l.push_back(j.length);
    u.push_back(j.mean_u);
    t.push_back(j.duration);
  }
  JumpSummary s;
  s.height = mean_std(h);
  s.length = mean_std(l);
  s.mean_u = mean_std(u);
  s.duration = mean_std(t);
  s.jumps = static_cast<long long>(h.size());
  return s;
}

void write_jumps_csv(const std::string& path, const std::vector<Jump>& jumps) {
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out << "id,jump,start_time,H_over_d,L_over_d,up_over_ustar,duration\n";
  out.precision(9);
  for (const auto& j : jumps)
    out << j.id << ',' << j.index << ',' << j.start_time << ',' << j.height << ',' << j.length
        << ',' << j.mean_u << ',' << j.duration << '\n';
  file.commit();
}

} // namespace salto
