#include "sizing/motor_compare.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace momav::sizing {

MotorComparison compare_motors(const MotorModel& a, const MotorModel& b, Interval band, int points) {
  MotorComparison c;
  const Interval ra = a.thrust_range(), rb = b.thrust_range();
  c.common_thrust_N = {std::max(ra.min, rb.min), std::min(ra.max, rb.max)};
  if (!(c.common_thrust_N.max > c.common_thrust_N.min))
    throw MotorRangeError("motor compare", "thrust", "the two runs have no thrust range in common");
  if (!(band.min <= band.max) || !c.common_thrust_N.contains(band.min) || !c.common_thrust_N.contains(band.max))
    throw MotorRangeError("motor compare", "--band",
                          fmt::format("{:.2f}..{:.2f} N is not inside the common fitted range {:.2f}..{:.2f} N",
                                      band.min, band.max, c.common_thrust_N.min, c.common_thrust_N.max));
  auto point = [&](double T) {
    RelativeEfficiencyPoint p;
    p.thrust_N = T;
    p.power_A_W = a.power(T);
    p.power_B_W = b.power(T);
    p.relative = p.power_A_W / p.power_B_W;
    return p;
  };
  for (int k = 0; k < points; ++k)
    c.curve.push_back(point(c.common_thrust_N.min + (c.common_thrust_N.max - c.common_thrust_N.min) * k / (points - 1)));
  c.band_N = band;
  const int m = 51;
  double sum = 0;
  c.band_min = 1e300;
  c.band_max = -1e300;
  for (int k = 0; k < m; ++k) {
    const double r = point(band.min + (band.max - band.min) * k / (m - 1)).relative;
    sum += r;
    c.band_min = std::min(c.band_min, r);
    c.band_max = std::max(c.band_max, r);
  }
  c.band_relative = sum / m;
  return c;
}

}  // namespace momav::sizing
