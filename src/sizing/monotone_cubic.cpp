#include "sizing/monotone_cubic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace momav::sizing {

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("MonotoneCubic: need >= 2 points and equal sizes");
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (!(x_[k + 1] > x_[k])) throw std::invalid_argument("MonotoneCubic: x must be strictly increasing");
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x_[k + 1] - x_[k];
    s[k] = (y_[k + 1] - y_[k]) / h[k];
  }
  d_.assign(n, 0.0);
  if (n == 2) {
    d_[0] = d_[1] = s[0];
    return;
  }
  // Interior: weighted harmonic mean of the neighbouring secants (Fritsch-Butland, as in PCHIP).
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (s[k - 1] * s[k] <= 0) continue;
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    d_[k] = (w1 + w2) / (w1 / s[k - 1] + w2 / s[k]);
  }
  // Ends: one-sided three-point formula, limited to keep monotonicity.
  auto end_slope = [](double h0, double h1, double s0, double s1) {
    double d = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if (d * s0 <= 0) d = 0;
    else if (s0 * s1 <= 0 && std::abs(d) > 3 * std::abs(s0)) d = 3 * s0;
    return d;
  };
  d_[0] = end_slope(h[0], h[1], s[0], s[1]);
  d_[n - 1] = end_slope(h[n - 2], h[n - 3], s[n - 2], s[n - 3]);
}

double MonotoneCubic::operator()(double x) const noexcept {
  const std::size_t n = x_.size();
  if (x <= x_[0]) return y_[0] + d_[0] * (x - x_[0]);
  if (x >= x_[n - 1]) return y_[n - 1] + d_[n - 1] * (x - x_[n - 1]);
  const std::size_t k = std::size_t(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double h = x_[k + 1] - x_[k], t = (x - x_[k]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_[k] + (t3 - 2 * t2 + t) * h * d_[k] + (-2 * t3 + 3 * t2) * y_[k + 1] +
         (t3 - t2) * h * d_[k + 1];
}

double MonotoneCubic::derivative(double x) const noexcept {
  const std::size_t n = x_.size();
  if (x <= x_[0]) return d_[0];
  if (x >= x_[n - 1]) return d_[n - 1];
  const std::size_t k = std::size_t(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double h = x_[k + 1] - x_[k], t = (x - x_[k]) / h;
  const double t2 = t * t;
  return ((6 * t2 - 6 * t) * y_[k] + (-6 * t2 + 6 * t) * y_[k + 1]) / h + (3 * t2 - 4 * t + 1) * d_[k] +
         (3 * t2 - 2 * t) * d_[k + 1];
}

double MonotoneCubic::inverse(double y) const noexcept {
  const std::size_t n = x_.size();
  if (y <= y_[0]) return d_[0] > 0 ? x_[0] + (y - y_[0]) / d_[0] : x_[0];
  if (y >= y_[n - 1]) return d_[n - 1] > 0 ? x_[n - 1] + (y - y_[n - 1]) / d_[n - 1] : x_[n - 1];
  const std::size_t k = std::size_t(std::upper_bound(y_.begin(), y_.end(), y) - y_.begin()) - 1;
  double a = x_[k], b = x_[k + 1];
  double x = a + (b - a) * (y - y_[k]) / (y_[k + 1] - y_[k]);
  for (int it = 0; it < 60; ++it) {  // safeguarded Newton in the bracketing interval
    const double f = (*this)(x) - y;
    if (std::abs(f) <= 1e-13 * std::max(1.0, std::abs(y))) break;
    if (f > 0) b = x; else a = x;
    const double d = derivative(x);
    double next = d > 0 ? x - f / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (b - a < 1e-15) break;
    x = next;
  }
  return x;
}

bool MonotoneCubic::increasing() const {
  for (std::size_t k = 0; k + 1 < y_.size(); ++k)
    if (!(y_[k + 1] > y_[k])) return false;
  return true;
}

}  // namespace momav::sizing
