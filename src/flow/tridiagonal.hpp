#pragma once
// Thomas algorithm for many independent tridiagonal systems that share their
// coefficients and lie side by side in memory: the system index runs fastest
// (contiguous, so the inner loop vectorises) and row j sits `row_stride` apart.
//   lower[j] x[j-1] + diag[j] x[j] + upper[j] x[j+1] = rhs[j],  j = 0..n-1
#include <cstddef>
#include <vector>

namespace salto {

class SharedTridiagonal {
public:
  SharedTridiagonal() = default;
  // Factorises once; lower[0] and upper[n-1] are ignored.
  SharedTridiagonal(const std::vector<double>& lower, const std::vector<double>& diag,
                    const std::vector<double>& upper)
      : lower_(lower), upper_prime_(diag.size()), inv_pivot_(diag.size()) {
    const std::size_t n = diag.size();
    double prev_upper = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double pivot = diag[j] - (j > 0 ? lower[j] * prev_upper : 0.0);
      inv_pivot_[j] = 1.0 / pivot;
      upper_prime_[j] = (j + 1 < n ? upper[j] : 0.0) * inv_pivot_[j];
      prev_upper = upper_prime_[j];
    }
  }

  // Solves in place for `count` systems starting at `x` (system s, row j at
  // x[s + j * row_stride]).
  void solve(double* x, std::ptrdiff_t row_stride, int count) const {
    const std::size_t n = inv_pivot_.size();
    for (int s = 0; s < count; ++s)
      x[s] *= inv_pivot_[0];
    for (std::size_t j = 1; j < n; ++j) {
      double* row = x + static_cast<std::ptrdiff_t>(j) * row_stride;
      const double* prev = row - row_stride;
      const double l = lower_[j], m = inv_pivot_[j];
      for (int s = 0; s < count; ++s)
        row[s] = (row[s] - l * prev[s]) * m;
    }
    for (std::size_t j = n - 1; j-- > 0;) {
      double* row = x + static_cast<std::ptrdiff_t>(j) * row_stride;
      const double* next = row + row_stride;
      const double c = upper_prime_[j];
      for (int s = 0; s < count; ++s)
        row[s] -= c * next[s];
    }
  }

  [[nodiscard]] std::size_t size() const { return inv_pivot_.size(); }

private:
  std::vector<double> lower_, upper_prime_, inv_pivot_;
};

} // namespace salto
