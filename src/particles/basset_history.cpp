#include "particles/basset_history.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace salto {

namespace {
// van Hinsberg, ten Thije Boonkkamp & Clercx (2011), m = 10 (as tabulated in
// Kratos' SwimmingDEMApplication): t^(-1/2) ~ sum a_i sqrt(e/T_i) exp(-t/(2 T_i)),
// T_i = t_i t_win.
constexpr double kTilde[10] = {0.1, 0.3, 1, 3, 10, 40, 190, 1000, 6500, 50000};
constexpr double kA[10] = {0.23477481312586, 0.28549576238194, 0.28479416718255, 0.26149775537574,
                           0.32056200511938, 0.35354490689146, 0.39635904496921, 0.42253908596514,
                           0.48317384225265, 0.63661146557001};
// steps, w_last (3), w0 (3), the first step's length in h: the vectors after
// it start on a lane boundary.
constexpr std::size_t kHeader = 8;
// The tail's terms and the ring's steps hold x, y, z and a zero lane: one
// four-wide operation per term or step.
constexpr std::size_t kLanes = 4;
using Lanes = Eigen::Array4d;
Eigen::Map<const Lanes> lanes(const double* p) {
  return Eigen::Map<const Lanes>(p);
}
Eigen::Map<Lanes> lanes(double* p) {
  return Eigen::Map<Lanes>(p);
}
} // namespace

BassetHistory::BassetHistory(BassetMethod method, int window, double h, bool initial_slip)
    : method_(method), window_(window), h_(h), sqrt_h_(std::sqrt(h)),
      whole_step_gain_(4.0 / (3.0 * std::sqrt(h))), initial_slip_(initial_slip),
      stride_(kHeader + kLanes * kTerms + kLanes * static_cast<std::size_t>(window)) {
  for (int m = 0; m < window; ++m) {
    weight_[kAtNow].push_back(lag_weight(m, false, 1.0));
    weight_[kStepMean].push_back(lag_weight(m, true, 1.0));
  }
  const double t_win = window * h;
  for (int i = 0; i < kTerms; ++i) {
    const double T = kTilde[i] * t_win;
    const double decay = std::exp(-h / (2.0 * T));
    tail_decay_.push_back(decay);
    // Weight of a step entering the tail at lag `window`: int exp(-s/2T) ds over it.
    tail_entry_.push_back(2.0 * T * std::exp(-t_win / (2.0 * T)) * (1.0 - decay));
    const double coefficient = kA[i] * std::sqrt(std::exp(1.0) / T);
    tail_coefficient_[kAtNow].push_back(coefficient);
    // The term's mean over the coming step: exp(-s/2T) averaged over s in [0, h].
    tail_coefficient_[kStepMean].push_back(coefficient * (1.0 - decay) * 2.0 * T / h);
  }
}

double BassetHistory::lag_weight(long long m, bool step_mean, double phi) const {
  // A step of length phi h that ended m steps before t_n, per unit of its
  // slip change over h: (1/phi) int over it of (t - tau)^(-1/2) at t = t_n,
  // 2 sqrt(h) (sqrt(m + phi) - sqrt(m)) / phi, or the mean of that over
  // t in [t_n, t_n + h], (4/3) sqrt(h) ((m + 1 + phi)^(3/2) - (m + phi)^(3/2)
  // - (m + 1)^(3/2) + m^(3/2)) / phi.
  const auto q = static_cast<double>(m);
  if (!step_mean) return 2.0 * sqrt_h_ * (std::sqrt(q + phi) - std::sqrt(q)) / phi;
  auto p32 = [](double v) { return v * std::sqrt(v); };
  return (4.0 / 3.0) * sqrt_h_ * (p32(q + 1.0 + phi) - p32(q + phi) - p32(q + 1.0) + p32(q)) / phi;
}

void BassetHistory::resize(std::size_t n) {
  data_.resize(n * stride_, 0.0);
  if (method_ == BassetMethod::Full) full_.resize(n);
}

void BassetHistory::reset(std::size_t p, const Vec3& w0, double first_step) {
  double* s = state(p);
  std::fill(s, s + stride_, 0.0);
  for (int c = 0; c < 3; ++c)
    s[1 + c] = s[4 + c] = w0[c];
  s[kFirstStepSlot] = std::clamp(first_step, kShortestFirstStep, 1.0);
  if (method_ == BassetMethod::Full) full_[p].clear();
}

Vec3 BassetHistory::integral(std::size_t p) const {
  return history(p, kAtNow);
}

Vec3 BassetHistory::step_mean(std::size_t p) const {
  return history(p, kStepMean);
}

Vec3 BassetHistory::last_slip(std::size_t p) const {
  const double* s = state(p);
  return {s[1], s[2], s[3]};
}

double BassetHistory::own_step_gain(std::size_t p) const {
  // The coming step's g = (w_end - w_last) / (phi h), weighted by the mean over
  // the step of 2 sqrt(t - t_n): (4/3) sqrt(phi h); phi < 1 for the part of a
  // step left after the impact that restarted the history.
  const double* s = state(p);
  if (s[0] == 0.0 && s[kFirstStepSlot] > 0.0 && s[kFirstStepSlot] < 1.0)
    return 4.0 / (3.0 * std::sqrt(s[kFirstStepSlot] * h_));
  return whole_step_gain_;
}

Vec3 BassetHistory::history(std::size_t p, int when) const {
  const double* s = state(p);
  const auto steps = static_cast<long long>(s[0]);
  const auto& weight = weight_[when];
  const double phi = s[kFirstStepSlot] > 0.0 ? s[kFirstStepSlot] : 1.0;
  Vec3 b = Vec3::Zero();
  if (method_ == BassetMethod::Full) {
    const auto& g = full_[p]; // oldest first, 3 per step
    const std::size_t n = g.size() / 3;
    for (std::size_t j = 0; j < n; ++j) {
      const double wgt =
          lag_weight(static_cast<long long>(n - 1 - j), when == kStepMean, j == 0 ? phi : 1.0);
      for (int c = 0; c < 3; ++c)
        b[c] += wgt * g[3 * j + c];
    }
  } else {
    const double* tail = s + kHeader;
    const double* ring = tail + kLanes * kTerms;
    const long long in_window = std::min<long long>(steps, window_);
    // Newest first: lag m sits m slots back from the last slot written, in
    // two straight runs (down to slot 0, then down from the ring's end).
    const long long newest = steps > 0 ? (steps - 1) % window_ : 0;
    const long long before_wrap = std::min(in_window, newest + 1);
    Lanes sum = Lanes::Zero();
    for (long long m = 0; m < before_wrap; ++m)
      sum += weight[static_cast<std::size_t>(m)] * lanes(ring + kLanes * (newest - m));
    for (long long m = before_wrap; m < in_window; ++m)
      sum += weight[static_cast<std::size_t>(m)] * lanes(ring + kLanes * (newest - m + window_));
    for (int i = 0; i < kTerms; ++i)
      sum += tail_coefficient_[when][static_cast<std::size_t>(i)] * lanes(tail + kLanes * i);
    // The first step after the reset (ring slot 0 while in the window) was
    // phi h long: its own weight instead of a whole step's.
    if (phi < 1.0 && steps >= 1 && steps <= window_) {
      const long long m = steps - 1;
      sum += (lag_weight(m, when == kStepMean, phi) - weight[static_cast<std::size_t>(m)]) *
             lanes(ring);
    }
    b = Vec3(sum[0], sum[1], sum[2]);
  }
  if (initial_slip_) {
    // w0 / sqrt(t - t0) averaged over the coming step (singular at t0: the
    // mean is what a step can use, at t_n and over the step alike); t_n - t0
    // is (steps - 1 + phi) h after the first step, phi h long.
    double avg = 2.0 / (std::sqrt(phi) * sqrt_h_);
    if (steps > 0) {
      const double tn = static_cast<double>(steps) - 1.0 + phi;
      avg = 2.0 * (std::sqrt(tn + 1.0) - std::sqrt(tn)) / sqrt_h_;
    }
    for (int c = 0; c < 3; ++c)
      b[c] += s[4 + c] * avg;
  }
  return b;
}

void BassetHistory::push(std::size_t p, const Vec3& w_new) {
  double* s = state(p);
  const auto steps = static_cast<long long>(s[0]);
  double g[3];
  for (int c = 0; c < 3; ++c) {
    g[c] = (w_new[c] - s[1 + c]) / h_;
    s[1 + c] = w_new[c];
  }
  if (method_ == BassetMethod::Full) {
    full_[p].insert(full_[p].end(), g, g + 3);
  } else {
    double* tail = s + kHeader;
    double* ring = tail + kLanes * kTerms;
    double* slot = ring + kLanes * static_cast<std::size_t>(steps % window_);
    // The oldest window entry (in the slot about to be written) moves into
    // the exponential tail.
    const bool enters_tail = steps >= window_;
    for (int i = 0; i < kTerms; ++i) {
      auto term = lanes(tail + kLanes * i);
      term *= tail_decay_[static_cast<std::size_t>(i)];
      if (enters_tail) term += tail_entry_[static_cast<std::size_t>(i)] * lanes(slot);
    }
    for (int c = 0; c < 3; ++c)
      slot[c] = g[c];
  }
  s[0] = static_cast<double>(steps + 1);
}

void BassetHistory::copy(std::size_t from, std::size_t to) {
  if (from == to) return;
  std::copy(state(from), state(from) + stride_, state(to));
  if (method_ == BassetMethod::Full) full_[to] = full_[from];
}

void BassetHistory::permute(const std::vector<std::size_t>& order) {
  std::vector<double> out(data_.size());
  for (std::size_t q = 0; q < order.size(); ++q)
    std::copy(state(order[q]), state(order[q]) + stride_, out.data() + q * stride_);
  data_.swap(out);
  if (method_ == BassetMethod::Full) {
    std::vector<std::vector<double>> full(full_.size());
    for (std::size_t q = 0; q < order.size(); ++q)
      full[q] = std::move(full_[order[q]]);
    full_.swap(full);
  }
}

void BassetHistory::pack(std::size_t p, std::vector<double>& out) const {
  out.insert(out.end(), state(p), state(p) + stride_);
}

void BassetHistory::unpack(std::size_t p, const double* in) {
  std::copy(in, in + stride_, state(p));
}

const std::vector<double>& BassetHistory::full_history(std::size_t p) const {
  static const std::vector<double> none;
  return method_ == BassetMethod::Full ? full_[p] : none;
}

void BassetHistory::set_full_history(std::size_t p, std::vector<double> history) {
  if (method_ == BassetMethod::Full) full_[p] = std::move(history);
}

} // namespace salto
