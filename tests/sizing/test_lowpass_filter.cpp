#include <gtest/gtest.h>

#include <cmath>

#include "sizing/lowpass_filter.hpp"

using namespace momav::sizing;

namespace {
std::vector<double> sine(double f, double fs, int n) {
  std::vector<double> x(n);
  for (int k = 0; k < n; ++k) x[k] = std::sin(2 * M_PI * f * k / fs);
  return x;
}
double rms_middle(const std::vector<double>& x) {
  double s = 0;
  const std::size_t a = x.size() / 4, b = 3 * x.size() / 4;
  for (std::size_t k = a; k < b; ++k) s += x[k] * x[k];
  return std::sqrt(s / double(b - a));
}
}  // namespace

TEST(LowpassFilter, ConstantAndRampPassUnchanged) {
  std::vector<double> c(500, 3.5), r(500);
  for (int k = 0; k < 500; ++k) r[k] = 0.01 * k - 2;
  const auto yc = lowpass_zero_phase(c, 100, 0.5), yr = lowpass_zero_phase(r, 100, 0.5);
  for (int k = 0; k < 500; ++k) {
    EXPECT_NEAR(yc[k], 3.5, 1e-9);
    EXPECT_NEAR(yr[k], r[k], 1e-5);
  }
}

// Forward-backward 2nd-order Butterworth: |H|^2 = 1 / (1 + (f/fc)^4).
TEST(LowpassFilter, GainMatchesSquaredButterworth) {
  const double fs = 100, fc = 0.5;
  for (double f : {0.0625, 0.5, 2.0, 10.0}) {
    const auto y = lowpass_zero_phase(sine(f, fs, 8000), fs, fc);
    const double expected = 1.0 / (1.0 + std::pow(f / fc, 4));  // bilinear warping is negligible here
    EXPECT_NEAR(rms_middle(y) / (1 / std::sqrt(2.0)), expected, 0.01 * expected + 2e-4) << f << " Hz";
  }
}

TEST(LowpassFilter, NoPhaseDelay) {
  const double fs = 100;
  const auto x = sine(0.1, fs, 4000);
  const auto y = lowpass_zero_phase(x, fs, 0.5);
  for (std::size_t k = 1000; k < 3000; ++k) EXPECT_NEAR(y[k], x[k], 2e-3);
}

TEST(LowpassFilter, ResampleIsExactOnLinesAndAveragesDuplicates) {
  const std::vector<double> t = {0.0, 0.013, 0.013, 0.031, 0.05};
  const std::vector<double> x = {1.0, 1.0 + 0.013 * 2 - 0.1, 1.0 + 0.013 * 2 + 0.1, 1.0 + 0.031 * 2, 1.0 + 0.05 * 2};
  const auto y = resample_uniform(t, x, 0.0, 0.05, 100);
  ASSERT_EQ(y.size(), 6u);
  for (std::size_t k = 0; k < y.size(); ++k) EXPECT_NEAR(y[k], 1.0 + 2 * 0.01 * double(k), 1e-12);
}
