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
constexpr std::size_t kHeader = BassetHistory::kHeader, kLanes = BassetHistory::kLanes;
using Lanes = Eigen::Array4d;
Eigen::Map<const Lanes> lanes(const double* p) {
  return Eigen::Map<const Lanes>(p);
}
Eigen::Map<Lanes> lanes(double* p) {
  return Eigen::Map<Lanes>(p);
}

// The window and tail sums of N grains side by side, lag by lag: each grain's
// additions in the order one grain alone takes them (newest lag first, then
// the tail's terms), N independent chains in flight. The lags a young
// history has not reached yet read the zeros its reset left in the ring:
// adding w * 0 leaves a sum that never is -0 unchanged, bit for bit.
template <int N>
void window_tail_sums(const double* const* state, std::size_t header, long long window,
                      const double* weight, const double* coefficient, int terms, Lanes* sum) {
  const double* ring[N];
  const double* tail[N];
  long long slot[N];
  for (int l = 0; l < N; ++l) {
    const auto steps = static_cast<long long>(state[l][0]);
    tail[l] = state[l] + header;
    ring[l] = tail[l] + kLanes * static_cast<std::size_t>(terms);
    slot[l] = steps > 0 ? (steps - 1) % window : 0; // the newest lag's
    sum[l] = Lanes::Zero();
  }
  for (long long m = 0; m < window; ++m) {
    const double w = weight[m];
    for (int l = 0; l < N; ++l) {
      sum[l] += w * lanes(ring[l] + kLanes * slot[l]);
      slot[l] = slot[l] == 0 ? window - 1 : slot[l] - 1;
    }
  }
  for (int i = 0; i < terms; ++i) {
    const double c = coefficient[i];
    for (int l = 0; l < N; ++l)
      sum[l] += c * lanes(tail[l] + kLanes * static_cast<std::size_t>(i));
  }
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
  if (method_ == BassetMethod::Full) return with_initial_slip(p, full_sum(p, when));
  const double* s = state(p);
  Lanes sum;
  window_tail_sums<1>(&s, kHeader, window_, weight_[when].data(), tail_coefficient_[when].data(),
                      kTerms, &sum);
  return with_initial_slip(p, with_first_step(p, when, sum));
}

void BassetHistory::step_means(std::size_t n, Vec3* out) const {
  // Four grains at a time: four chains of 42 dependent additions in flight.
  constexpr int kBlock = 4;
  std::size_t p = 0;
  if (method_ == BassetMethod::WindowTail)
    for (; p + kBlock <= n; p += kBlock) {
      const double* s[kBlock];
      for (int l = 0; l < kBlock; ++l)
        s[l] = state(p + static_cast<std::size_t>(l));
      Lanes sum[kBlock];
      window_tail_sums<kBlock>(s, kHeader, window_, weight_[kStepMean].data(),
                               tail_coefficient_[kStepMean].data(), kTerms, sum);
      for (int l = 0; l < kBlock; ++l) {
        const std::size_t q = p + static_cast<std::size_t>(l);
        out[q] = with_initial_slip(q, with_first_step(q, kStepMean, sum[l]));
      }
    }
  for (; p < n; ++p)
    out[p] = history(p, kStepMean);
}

Vec3 BassetHistory::full_sum(std::size_t p, int when) const {
  const double* s = state(p);
  const double phi = first_step_phi(s);
  const auto& g = full_[p]; // oldest first, 3 per step
  const std::size_t n = g.size() / 3;
  Vec3 b = Vec3::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    const double wgt =
        lag_weight(static_cast<long long>(n - 1 - j), when == kStepMean, j == 0 ? phi : 1.0);
    for (int c = 0; c < 3; ++c)
      b[c] += wgt * g[3 * j + c];
  }
  return b;
}

Vec3 BassetHistory::with_first_step(std::size_t p, int when, Eigen::Array4d sum) const {
  // The first step after the reset (ring slot 0 while in the window) was
  // phi h long: its own weight instead of a whole step's.
  const double* s = state(p);
  const auto steps = static_cast<long long>(s[0]);
  const double phi = first_step_phi(s);
  if (phi < 1.0 && steps >= 1 && steps <= window_) {
    const long long m = steps - 1;
    const double* ring = s + kHeader + kLanes * kTerms;
    sum += (lag_weight(m, when == kStepMean, phi) - weight_[when][static_cast<std::size_t>(m)]) *
           lanes(ring);
  }
  return {sum[0], sum[1], sum[2]};
}

Vec3 BassetHistory::with_initial_slip(std::size_t p, Vec3 b) const {
  if (!initial_slip_) return b;
  // w0 / sqrt(t - t0) averaged over the coming step (singular at t0: the
  // mean is what a step can use, at t_n and over the step alike); t_n - t0
  // is (steps - 1 + phi) h after the first step, phi h long.
  const double* s = state(p);
  const auto steps = static_cast<long long>(s[0]);
  const double phi = first_step_phi(s);
  double avg = 2.0 / (std::sqrt(phi) * sqrt_h_);
  if (steps > 0) {
    const double tn = static_cast<double>(steps) - 1.0 + phi;
    avg = 2.0 * (std::sqrt(tn + 1.0) - std::sqrt(tn)) / sqrt_h_;
  }
  for (int c = 0; c < 3; ++c)
    b[c] += s[4 + c] * avg;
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
