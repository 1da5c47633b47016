#pragma once
// A convergence study's verdict: the observed order is the method's, within a
// stated band on both sides. Too low is a bug in the method; too high says the
// test no longer sees the error it was written for (an exact case, or a grid
// too coarse to be asymptotic). Use as EXPECT_TRUE(order_within(...)).
#include <gtest/gtest.h>

#include <cmath>

namespace salto::test {

inline ::testing::AssertionResult order_within(double observed, double method_order,
                                               double band = 0.2) {
  if (std::abs(observed - method_order) <= band) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "observed order " << observed << ", the method's " << method_order << " +- " << band;
}

} // namespace salto::test
