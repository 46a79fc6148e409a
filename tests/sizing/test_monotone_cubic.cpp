#include <gtest/gtest.h>

#include <cmath>

#include "sizing/monotone_cubic.hpp"

using namespace momav::sizing;

TEST(MonotoneCubic, InterpolatesKnotsAndLinesExactly) {
  const MonotoneCubic f({0, 1, 2, 4}, {1, 3, 5, 9});  // y = 2x + 1
  for (double x : {0.0, 0.3, 1.0, 1.7, 3.1, 4.0}) EXPECT_NEAR(f(x), 2 * x + 1, 1e-12);
  EXPECT_NEAR(f(-1), -1, 1e-12);  // tangent extension
  EXPECT_NEAR(f(5), 11, 1e-12);
}

TEST(MonotoneCubic, SmoothFunctionToFewTenthsOfAPercent) {
  std::vector<double> x, y;
  for (double u = 0.2; u < 0.81; u += 0.05) x.push_back(u), y.push_back(22 * u * u + 2 * u);
  const MonotoneCubic f(x, y);
  for (double u = 0.2; u < 0.8; u += 0.0123) EXPECT_NEAR(f(u), 22 * u * u + 2 * u, 0.003 * (22 * u * u + 2 * u));
}

TEST(MonotoneCubic, NoOvershootOnAStep) {
  const MonotoneCubic f({0, 1, 2, 3, 4}, {0, 0, 1, 1, 1});
  for (double x = 0; x <= 4; x += 0.01) {
    EXPECT_GE(f(x), -1e-12);
    EXPECT_LE(f(x), 1 + 1e-12);
  }
}

TEST(MonotoneCubic, DerivativeMatchesFiniteDifferences) {
  const MonotoneCubic f({0.2, 0.3, 0.45, 0.6, 0.8}, {1.0, 2.5, 5.0, 9.0, 12.0});
  for (double x = 0.21; x < 0.79; x += 0.037) {
    const double h = 1e-6;
    EXPECT_NEAR(f.derivative(x), (f(x + h) - f(x - h)) / (2 * h), 1e-4);
  }
}

TEST(MonotoneCubic, InverseUndoesTheCurve) {
  const MonotoneCubic f({0.2, 0.3, 0.45, 0.6, 0.8}, {1.0, 2.5, 5.0, 9.0, 12.0});
  for (double x = 0.0; x < 1.0; x += 0.0311) EXPECT_NEAR(f.inverse(f(x)), x, 1e-10);
}

TEST(MonotoneCubic, RejectsBadKnots) {
  EXPECT_THROW(MonotoneCubic({0, 0}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(MonotoneCubic({0}, {1}), std::invalid_argument);
  EXPECT_THROW(MonotoneCubic({0, 1}, {1}), std::invalid_argument);
}
