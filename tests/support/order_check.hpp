#pragma once
// A convergence study's verdict: the observed order is the method's, within a
// stated band on both sides. Too low is a bug in the method; too high says the
// test no longer sees the error it was written for (an exact case, or a grid
// too coarse to be asymptotic).
#include <gtest/gtest.h>

namespace salto::test {

inline void expect_order(double observed, double method_order, double band = 0.2) {
  EXPECT_NEAR(observed, method_order, band)
      << "observed order " << observed << ", the method's " << method_order << " +- " << band;
}

} // namespace salto::test
