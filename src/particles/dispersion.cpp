#include "particles/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace salto {

DispersionStats::DispersionStats(double interval, int origin_every, int max_lag)
    : interval_(interval), origin_every_(origin_every), max_lag_(max_lag), count_(max_lag + 1, 0.0),
      sx_(max_lag + 1, 0.0), sxx_(max_lag + 1, 0.0), sz_(max_lag + 1, 0.0), szz_(max_lag + 1, 0.0) {
}

void DispersionStats::sample(const std::vector<std::uint64_t>& ids, const std::vector<double>& x,
                             const std::vector<double>& z) {
  if (samples_ % origin_every_ == 0) origins_.push_back({samples_, ids, x, z});
  std::unordered_map<std::uint64_t, std::size_t> where;
  where.reserve(ids.size());
  for (std::size_t p = 0; p < ids.size(); ++p)
    where[ids[p]] = p;
  for (const Origin& o : origins_) {
    const long long lag = samples_ - o.sample;
    for (std::size_t q = 0; q < o.ids.size(); ++q) {
      const auto it = where.find(o.ids[q]);
      if (it == where.end()) continue; // left the run
      const double dx = x[it->second] - o.x0[q], dz = z[it->second] - o.z0[q];
      count_[lag] += 1.0;
      sx_[lag] += dx;
      sxx_[lag] += dx * dx;
      sz_[lag] += dz;
      szz_[lag] += dz * dz;
    }
  }
  ++samples_;
  origins_.erase(std::remove_if(origins_.begin(), origins_.end(),
                                [&](const Origin& o) { return samples_ - o.sample > max_lag_; }),
                 origins_.end());
}

DispersionStats::Curve DispersionStats::curve() const {
  Curve c;
  for (int lag = 1; lag <= max_lag_; ++lag) {
    const double n = count_[lag];
    if (n < 2) continue;
    const double mx = sx_[lag] / n, mz = sz_[lag] / n;
    c.lag.push_back(lag * interval_);
    c.var_x.push_back(std::max(sxx_[lag] / n - mx * mx, 0.0));
    c.var_z.push_back(std::max(szz_[lag] / n - mz * mz, 0.0));
  }
  return c;
}

DispersionStats::Fit DispersionStats::fit(const Curve& c, bool spanwise, double t_min,
                                          double t_max) {
  Fit f;
  f.t_min = t_min;
  f.t_max = t_max;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < c.lag.size(); ++i) {
    const double v = spanwise ? c.var_z[i] : c.var_x[i];
    if (c.lag[i] < t_min || c.lag[i] > t_max || v <= 0.0) continue;
    const double lx = std::log(c.lag[i]), ly = std::log(v);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    ++f.points;
  }
  if (f.points < 2) return f;
  const double slope = (f.points * sxy - sx * sy) / (f.points * sxx - sx * sx);
  f.gamma = 0.5 * slope;
  return f;
}

} // namespace salto
