#include "sizing/lowpass_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace momav::sizing {
namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

Biquad butterworth2(double fs, double fc) {
  const double K = std::tan(M_PI * fc / fs);
  const double norm = 1.0 / (1.0 + M_SQRT2 * K + K * K);
  Biquad q;
  q.b0 = K * K * norm;
  q.b1 = 2 * q.b0;
  q.b2 = q.b0;
  q.a1 = 2 * (K * K - 1) * norm;
  q.a2 = (1 - M_SQRT2 * K + K * K) * norm;
  return q;
}

// In place, direct form II transposed, starting in steady state for x[0].
void run(const Biquad& q, std::vector<double>& x) {
  if (x.empty()) return;
  double z2 = (q.b2 - q.a2) * x[0];
  double z1 = (q.b1 - q.a1) * x[0] + z2;
  for (double& v : x) {
    const double in = v;
    const double y = q.b0 * in + z1;
    z1 = q.b1 * in - q.a1 * y + z2;
    z2 = q.b2 * in - q.a2 * y;
    v = y;
  }
}

}  // namespace

std::vector<double> lowpass_zero_phase(const std::vector<double>& x, double fs, double fc) {
  if (!(fc > 0 && fc < fs / 2)) throw std::invalid_argument("lowpass_zero_phase: cutoff must be in (0, fs/2)");
  const std::size_t n = x.size();
  if (n < 2) return x;
  // Odd reflection about the end points, about three time constants long.
  const std::size_t pad = std::min<std::size_t>(n - 1, std::size_t(std::ceil(3.0 * fs / fc)));
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) y.push_back(2 * x[0] - x[k]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t k = 1; k <= pad; ++k) y.push_back(2 * x[n - 1] - x[n - 1 - k]);
  const Biquad q = butterworth2(fs, fc);
  run(q, y);
  std::reverse(y.begin(), y.end());
  run(q, y);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + pad, y.begin() + pad + n);
}

std::vector<double> resample_uniform(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                                     double rate_hz) {
  // Collapse equal time stamps to their mean.
  std::vector<double> tt, xx;
  tt.reserve(t.size());
  xx.reserve(t.size());
  for (std::size_t i = 0; i < t.size();) {
    std::size_t j = i;
    double sum = 0;
    while (j < t.size() && t[j] == t[i]) sum += x[j++];
    tt.push_back(t[i]);
    xx.push_back(sum / double(j - i));
    i = j;
  }
  std::vector<double> out;
  if (tt.empty() || !(t1 >= t0)) return out;
  const std::size_t m = std::size_t(std::floor((t1 - t0) * rate_hz + 1e-9)) + 1;
  out.reserve(m);
  std::size_t k = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double ti = t0 + double(i) / rate_hz;
    while (k + 1 < tt.size() && tt[k + 1] <= ti) ++k;
    if (k + 1 >= tt.size() || ti <= tt[k]) {
      out.push_back(ti <= tt[0] ? xx[0] : xx[k]);
    } else {
      const double w = (ti - tt[k]) / (tt[k + 1] - tt[k]);
      out.push_back(xx[k] + w * (xx[k + 1] - xx[k]));
    }
  }
  return out;
}

}  // namespace momav::sizing
