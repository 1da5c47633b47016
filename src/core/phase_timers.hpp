#pragma once
// Wall-time accumulators per named phase of a step, and a scoped stopwatch.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace salto {

class PhaseTimers {
public:
  double& slot(const std::string& name) {
    for (auto& [n, t] : phases_)
      if (n == name) return t;
    phases_.emplace_back(name, 0.0);
    return phases_.back().second;
  }
  [[nodiscard]] const std::vector<std::pair<std::string, double>>& phases() const {
    return phases_;
  }
  void reset() {
    for (auto& p : phases_)
      p.second = 0.0;
  }

private:
  std::vector<std::pair<std::string, double>> phases_;
};

class ScopedTimer {
public:
  explicit ScopedTimer(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
  double& sink_;
  std::chrono::steady_clock::time_point start_;
};

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace salto
