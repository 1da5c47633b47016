#include "flow/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

namespace salto {

FlowStatistics::FlowStatistics(const ChannelGrid& g)
    : g_(g), ny_(g.ny), sums_(static_cast<std::size_t>(Count) * g.ny, 0.0) {}

void FlowStatistics::sample(const ChannelFlow& flow) {
  const FlowState& s = flow.state();
  const Field3* nut = flow.nu_t();
  std::vector<double> plane(static_cast<std::size_t>(Count) * ny_, 0.0);
  for (int k = 0; k < g_.nz_local; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < g_.nx; ++i) {
        const double u = 0.5 * (s.u(i, j, k) + s.u(i + 1, j, k));
        const double v = 0.5 * (s.v(i, j, k) + s.v(i, j + 1, k));
        const double w = 0.5 * (s.w(i, j, k) + s.w(i, j, k + 1));
        double* row = plane.data() + j;
        row[U * ny_] += u;
        row[V * ny_] += v;
        row[W * ny_] += w;
        row[P * ny_] += s.p(i, j, k);
        row[UU * ny_] += u * u;
        row[VV * ny_] += v * v;
        row[WW * ny_] += w * w;
        row[UV * ny_] += u * v;
        if (nut) row[NUT * ny_] += (*nut)(i, j, k);
      }
  Comm(flow.comm()).sum_in_place(plane);
  const double inv = 1.0 / (static_cast<double>(g_.nx) * g_.nz);
  for (std::size_t q = 0; q < plane.size(); ++q)
    sums_[q] += plane[q] * inv;
  tau_sum_ += flow.wall_shear();
  // Over a rough bed the layer carries part of the stress: u_tau is the bed's
  // total stress, wall shear plus the layer's drag (at each of the two walls).
  if (const RoughnessForcing* r = flow.roughness())
    layer_sum_ += 0.5 * r->wall_parallel_drag(flow.state(), flow.comm());
  if (last_time_ >= 0.0) window_ += s.time - last_time_;
  last_time_ = s.time;
  ++samples_;
}

std::vector<ProfileRow> FlowStatistics::folded_profiles(const ChannelFlow& flow) const {
  std::vector<ProfileRow> rows;
  if (samples_ == 0) return rows;
  const FlowSummary sum = summary(flow);
  const double nu = flow.params().nu();
  const double ut = sum.u_tau, ut2 = ut * ut;
  const bool fold = flow.params().top == WallCondition::NoSlip;
  const int n = fold ? ny_ / 2 : ny_;
  for (int j = 0; j < n; ++j) {
    const int jm = ny_ - 1 - j; // mirror cell in the upper half
    auto avg = [&](Q q, double sign_upper) {
      return fold ? 0.5 * (mean(q, j) + sign_upper * mean(q, jm)) : mean(q, j);
    };
    auto var = [&](Q qq, Q q) {
      const double lo = mean(qq, j) - mean(q, j) * mean(q, j);
      const double hi = mean(qq, jm) - mean(q, jm) * mean(q, jm);
      return fold ? 0.5 * (lo + hi) : lo;
    };
    const double uv_lo = mean(UV, j) - mean(U, j) * mean(V, j);
    const double uv_hi = mean(UV, jm) - mean(U, jm) * mean(V, jm);
    ProfileRow r{};
    r.y_plus = g_.yc(j) * ut / nu;
    r.u_plus = avg(U, 1.0) / ut;
    r.urms_plus = std::sqrt(std::max(var(UU, U), 0.0)) / ut;
    r.vrms_plus = std::sqrt(std::max(var(VV, V), 0.0)) / ut;
    r.wrms_plus = std::sqrt(std::max(var(WW, W), 0.0)) / ut;
    r.uv_plus = (fold ? 0.5 * (uv_lo - uv_hi) : uv_lo) / ut2;
    r.nut_over_nu = avg(NUT, 1.0) / nu;
    rows.push_back(r);
  }
  return rows;
}

void FlowStatistics::reset() {
  std::fill(sums_.begin(), sums_.end(), 0.0);
  tau_sum_ = layer_sum_ = 0.0;
  samples_ = 0;
  window_ = 0.0;
  last_time_ = -1.0;
}

FlowSummary FlowStatistics::summary(const ChannelFlow& flow) const {
  FlowSummary out;
  out.samples = samples_;
  out.averaging_time = window_;
  if (samples_ == 0) return out;
  const double nu = flow.params().nu();
  const double n = static_cast<double>(samples_);
  out.u_tau = std::sqrt(std::max((tau_sum_ + layer_sum_) / n, 0.0));
  out.re_tau = out.u_tau / nu;
  out.re_tau_wall = std::sqrt(std::max(tau_sum_ / n, 0.0)) / nu;
  double bulk = 0.0;
  for (int j = 0; j < ny_; ++j)
    bulk += mean(U, j) * g_.dyc(j);
  const bool both = flow.params().top == WallCondition::NoSlip;
  out.u_bulk_plus = bulk / 2.0 / out.u_tau;
  // Centreline: average of the two cells around y = 1 (or the top cell).
  const double uc =
      both ? (ny_ % 2 ? mean(U, ny_ / 2) : 0.5 * (mean(U, ny_ / 2 - 1) + mean(U, ny_ / 2)))
           : mean(U, ny_ - 1);
  out.u_centre_plus = uc / out.u_tau;
  return out;
}

void FlowStatistics::write_csv(const std::string& path, const ChannelFlow& flow) const {
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out << "y_plus,U_plus,urms_plus,vrms_plus,wrms_plus,uv_plus,nut_over_nu\n";
  out.precision(10);
  for (const auto& r : folded_profiles(flow))
    out << r.y_plus << ',' << r.u_plus << ',' << r.urms_plus << ',' << r.vrms_plus << ','
        << r.wrms_plus << ',' << r.uv_plus << ',' << r.nut_over_nu << '\n';
  file.commit();
}

} // namespace salto
