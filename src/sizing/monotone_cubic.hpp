#pragma once
// Monotone piecewise-cubic interpolation (Fritsch-Carlson / PCHIP) through
// tabulated points: it keeps the data's monotonicity (no overshoot between
// points, unlike a polynomial fit), and outside the knots it continues along
// the end tangents. Evaluation is a binary search and a cubic: no allocation.
#include <vector>

namespace momav::sizing {

class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  // x strictly increasing, at least 2 points; throws std::invalid_argument otherwise.
  MonotoneCubic(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const noexcept;  // tangent extension outside [x0, xn]
  double derivative(double x) const noexcept;
  // The x with f(x) = y, for strictly increasing data (tangent extension outside).
  double inverse(double y) const noexcept;
  bool increasing() const;  // every y_{k+1} > y_k
  double x_min() const { return x_.front(); }
  double x_max() const { return x_.back(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_, d_;  // d_: slopes at the knots
};

}  // namespace momav::sizing
