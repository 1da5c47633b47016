#pragma once
// The Basset history integral B(t) = int_{t0}^{t} g(tau) (t - tau)^(-1/2) dtau,
// g = dw/dtau, w = u_f - u_p, on the particle's uniform step h, with g taken
// constant over each step and the kernel integrated exactly over it:
//   - WindowTail: the last `window` steps exactly, older ones through the
//     exponential fit of the kernel of van Hinsberg et al. (2011), m = 10
//     terms, updated recursively: O(window + 10) work and memory per particle;
//   - Full: every step since t0 (the O(n) reference it is tested against).
// After a reset at t0 with slip w0 != 0 the initial-slip term w0 / sqrt(t - t0)
// is added, averaged exactly over the coming step (it is singular at t0).
#include <vector>

#include <Eigen/Core>

#include "core/vec3.hpp"

namespace salto {

enum class BassetMethod { WindowTail, Full };

class BassetHistory {
public:
  BassetHistory(BassetMethod method, int window, double h, bool initial_slip);
  void resize(std::size_t n);
  // Restarts the history at t0 with slip w0; the step from t0 is first_step
  // (in units of h, at most 1) long: the rest of a step after an impact.
  void reset(std::size_t p, const Vec3& w0, double first_step = 1.0);
  // After a reset with nothing pushed: the first step is a whole one after all.
  void make_first_step_whole(std::size_t p) { state(p)[kFirstStepSlot] = 1.0; }
  // B at the current time t_n of particle p (without the 9/sqrt(pi Re*) factor).
  [[nodiscard]] Vec3 integral(std::size_t p) const;
  // The mean of B over the coming step [t_n, t_n + h] from the steps already
  // taken; the coming step's own part is own_step_gain() (w_end - last_slip(p)),
  // w_end the slip at its end. Held at B(t_n) instead, the force lags the
  // slip by a step: first order in h.
  [[nodiscard]] Vec3 step_mean(std::size_t p) const;
  // step_mean of grains 0 .. n - 1 into out[0 .. n - 1]: the same sums, bit
  // for bit, several grains' chains of additions at once.
  void step_means(std::size_t n, Vec3* out) const;
  [[nodiscard]] Vec3 last_slip(std::size_t p) const;
  [[nodiscard]] double own_step_gain(std::size_t p) const;
  // Asks for the lines push() reads and rewrites (the header, the tail and
  // the ring's oldest slot) ahead of it.
  void prefetch(std::size_t p) const {
    if (method_ != BassetMethod::WindowTail) return;
    const double* s = state(p);
    for (std::size_t at = 0; at < kHeaderAndTail; at += 8)
      __builtin_prefetch(s + at, 1);
    const auto steps = static_cast<long long>(s[0]);
    __builtin_prefetch(s + kHeaderAndTail + kLanes * (steps % window_), 1);
  }
  // Appends the slip at the end of the step just taken.
  void push(std::size_t p, const Vec3& w_new);
  // Copies the whole state of particle `from` to `to` (for compaction after migration).
  void copy(std::size_t from, std::size_t to);
  // Reorders the histories as ParticleStore::permute does the grains.
  void permute(const std::vector<std::size_t>& order);
  [[nodiscard]] std::size_t doubles_per_particle() const { return stride_; }
  void pack(std::size_t p, std::vector<double>& out) const;
  void unpack(std::size_t p, const double* in);
  // The Full method's whole history of particle p (3 values a step, oldest
  // first; empty for WindowTail), for checkpoints.
  [[nodiscard]] const std::vector<double>& full_history(std::size_t p) const;
  void set_full_history(std::size_t p, std::vector<double> history);
  [[nodiscard]] BassetMethod method() const { return method_; }

  static constexpr int kTerms = 10;
  // A grain's state: a header (steps, w_last (3), w0 (3), the first step's
  // length in h), so that the vectors after it start on a lane boundary; then
  // the tail's terms and the ring's steps, each x, y, z and a zero lane (one
  // four-wide operation per term or step).
  static constexpr std::size_t kHeader = 8, kLanes = 4;
  // A first step shorter than this (in h) is taken as this long.
  static constexpr double kShortestFirstStep = 1e-6;

private:
  static constexpr int kAtNow = 0, kStepMean = 1;
  static constexpr std::size_t kFirstStepSlot = 7; // in the header: steps, w_last, w0, this
  static constexpr std::size_t kHeaderAndTail = kHeader + kLanes * kTerms;
  // The first step's length in h from a grain's state (unset: a whole step).
  [[nodiscard]] static double first_step_phi(const double* s) {
    return s[kFirstStepSlot] > 0.0 ? s[kFirstStepSlot] : 1.0;
  }
  // The history part of B at t_n (kAtNow) or over the coming step (kStepMean).
  [[nodiscard]] Vec3 history(std::size_t p, int when) const;
  // Its parts: the Full method's sum; the first step's own weight added to a
  // window-and-tail sum (x, y, z, 0); the initial-slip term added to b.
  [[nodiscard]] Vec3 full_sum(std::size_t p, int when) const;
  [[nodiscard]] Vec3 with_first_step(std::size_t p, int when, Eigen::Array4d sum) const;
  [[nodiscard]] Vec3 with_initial_slip(std::size_t p, Vec3 b) const;
  // The exact kernel weight of the step m steps back, phi h long.
  [[nodiscard]] double lag_weight(long long m, bool step_mean, double phi) const;
  [[nodiscard]] double* state(std::size_t p) { return data_.data() + p * stride_; }
  [[nodiscard]] const double* state(std::size_t p) const { return data_.data() + p * stride_; }

  BassetMethod method_;
  int window_;
  double h_, sqrt_h_;
  double whole_step_gain_; // own_step_gain of a whole step
  bool initial_slip_;
  // Exact kernel weight of lag m = 0..window-1, at t_n and over the coming step.
  std::vector<double> weight_[2];
  std::vector<double> tail_decay_, tail_entry_, tail_coefficient_[2];
  // Per particle: [steps, w_last(3), w0(3), spare, tail F (4 x kTerms), ring g (4 x window)]
  // (x, y, z and a zero lane per term and step)
  std::size_t stride_;
  std::vector<double> data_;
  // Full method: the whole history per particle.
  std::vector<std::vector<double>> full_;
};

} // namespace salto
