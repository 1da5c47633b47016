#include "particles/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/errors.hpp"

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

namespace salto {

// [samples, origins, max_lag, then per origin: sample, n, ids(n), x0(n), z0(n),
//  then count, sx, sxx, sz, szz (max_lag + 1 each)]
std::vector<double> DispersionStats::raw() const {
  std::vector<double> r = {static_cast<double>(samples_), static_cast<double>(origins_.size()),
                           static_cast<double>(max_lag_)};
  for (const Origin& o : origins_) {
    r.push_back(static_cast<double>(o.sample));
    r.push_back(static_cast<double>(o.ids.size()));
    for (const std::uint64_t id : o.ids)
      r.push_back(static_cast<double>(id));
    r.insert(r.end(), o.x0.begin(), o.x0.end());
    r.insert(r.end(), o.z0.begin(), o.z0.end());
  }
  for (const auto* sums : {&count_, &sx_, &sxx_, &sz_, &szz_})
    r.insert(r.end(), sums->begin(), sums->end());
  return r;
}

void DispersionStats::set_raw(const std::vector<double>& r) {
  std::size_t at = 0;
  auto take = [&](double max_value) {
    if (at >= r.size() || r[at] < 0.0 || r[at] > max_value || r[at] != std::floor(r[at]))
      throw InputError("the dispersion record is not one of these settings (a corrupt file)");
    return r[at++];
  };
  const auto samples = static_cast<long long>(take(9e15));
  const auto origins = static_cast<std::size_t>(take(1e9));
  if (static_cast<int>(take(1e9)) != max_lag_)
    throw InputError("the dispersion record has another particles.stats.max_lag");
  std::vector<Origin> kept;
  for (std::size_t n = 0; n < origins; ++n) {
    Origin o;
    o.sample = static_cast<long long>(take(9e15));
    const auto count = static_cast<std::size_t>(take(static_cast<double>(r.size())));
    for (std::size_t q = 0; q < count; ++q)
      o.ids.push_back(static_cast<std::uint64_t>(take(9e15)));
    if (r.size() - at < 2 * count)
      throw InputError("the dispersion record is shorter than its origins (a corrupt file)");
    o.x0.assign(r.begin() + static_cast<std::ptrdiff_t>(at),
                r.begin() + static_cast<std::ptrdiff_t>(at + count));
    o.z0.assign(r.begin() + static_cast<std::ptrdiff_t>(at + count),
                r.begin() + static_cast<std::ptrdiff_t>(at + 2 * count));
    at += 2 * count;
    kept.push_back(std::move(o));
  }
  const std::size_t lags = static_cast<std::size_t>(max_lag_) + 1;
  if (r.size() - at != 5 * lags)
    throw InputError("the dispersion record is not one of these settings (a corrupt file)");
  for (auto* sums : {&count_, &sx_, &sxx_, &sz_, &szz_}) {
    sums->assign(r.begin() + static_cast<std::ptrdiff_t>(at),
                 r.begin() + static_cast<std::ptrdiff_t>(at + lags));
    at += lags;
  }
  samples_ = samples;
  origins_ = std::move(kept);
}

} // namespace salto
