// Hard case: the Basset history over 10^6 steps of one flight that never
// resets it (particles.basset.on_collision = "keep" over a long run). The
// window + tail method must keep its memory fixed and stay as close to the
// full O(n) quadrature at the end as after the first 10^5 steps (no drift of
// the recursive tail), whatever the round-off of 10^6 updates.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>

#include "particles/basset_history.hpp"

using salto::BassetHistory;
using salto::BassetMethod;
using salto::Vec3;

namespace {
long max_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
} // namespace

TEST(StabilityBasset, MillionStepsBoundedMemoryNoDrift) {
  constexpr long kSteps = 1000000;
  constexpr long kCheckEvery = 100000;
  const double h = 0.02; // d/u*, the thesis step
  BassetHistory fast(BassetMethod::WindowTail, 32, h, true);
  BassetHistory full(BassetMethod::Full, 32, h, true);
  fast.resize(1);
  full.resize(1);
  const std::size_t stride = fast.doubles_per_particle();
  const Vec3 w0(0.4, -0.3, 0.1);
  fast.reset(0, w0);
  full.reset(0, w0);
  // A slip like a hopping grain's: hop period 20 d/u*, a slower modulation
  // and an incommensurate spanwise part, around a mean slip.
  auto slip = [&](double t) {
    return Vec3(0.4 + 0.8 * std::sin(2 * M_PI * t / 20.0) * (1 + 0.3 * std::sin(t / 700.0)),
                -0.3 + 0.5 * std::cos(2 * M_PI * t / 20.0), 0.1 + 0.2 * std::sin(0.37 * t));
  };
  const long rss_before = max_rss_kib();
  double first_error = 0.0, worst_error = 0.0, scale = 0.0;
  for (long n = 1; n <= kSteps; ++n) {
    const Vec3 w = slip(static_cast<double>(n) * h);
    fast.push(0, w);
    full.push(0, w); // the reference: every step kept, O(n) to evaluate
    if (n % kCheckEvery != 0) continue;
    const Vec3 b_fast = fast.integral(0), b_full = full.integral(0);
    ASSERT_TRUE(b_fast.allFinite()) << "step " << n;
    const double error = (b_fast - b_full).norm() / b_full.norm();
    if (n == kCheckEvery) first_error = error;
    worst_error = std::max(worst_error, error);
    scale = std::max(scale, b_full.norm());
    std::printf("[ basset ] step %7ld: |B| = %.4f, window+tail vs full %.2e\n", n, b_full.norm(),
                error);
  }
  // Memory: the window + tail state is fixed per grain; the process grew by the
  // reference's 10^6 steps only (24 MB, up to twice that in vector capacity).
  EXPECT_EQ(fast.doubles_per_particle(), stride);
  const long grown_kib = max_rss_kib() - rss_before;
  std::printf("[ basset ] per-grain state %zu doubles; process grew %ld KiB (reference 23,438)\n",
              stride, grown_kib);
  EXPECT_LT(grown_kib, 3 * 23438);
  // No drift: the end is no further from the reference than the first check
  // (to 20 %), and within the kernel fit's floor.
  EXPECT_LT(worst_error, 1.2 * first_error + 1e-12);
  EXPECT_LT(worst_error, 1e-2);
}
