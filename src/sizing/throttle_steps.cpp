#include "sizing/throttle_steps.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "io/errors.hpp"
#include "sizing/lowpass_filter.hpp"

namespace momav::sizing {

std::vector<ThrottleStep> split_throttle_steps(const ThrustStandLog& log, const StepOptions& opt) {
  std::vector<ThrottleStep> steps;
  const std::size_t n = log.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && std::abs(log.throttle[j] - log.throttle[i]) <= opt.throttle_tolerance) ++j;
    ThrottleStep s;
    s.throttle = log.throttle[i];
    s.begin = i;
    s.end = j;
    s.t_begin = log.time_s[i];
    s.t_end = log.time_s[j - 1];
    if (s.throttle > opt.throttle_tolerance && s.t_end - s.t_begin >= opt.min_step_s) {
      if (!(s.t_end - s.t_begin <= opt.max_step_s))
        throw InputError(log.file, "com_ts",
                         fmt::format("throttle {} held from {} s to {} s, longer than {} s: is com_ts in seconds?",
                                     s.throttle, s.t_begin, s.t_end, opt.max_step_s));
      steps.push_back(s);
    }
    i = j;
  }
  if (steps.empty())
    throw InputError(log.file, "esc_setp",
                     fmt::format("no throttle steps (a set-point > 0 held for at least {} s)", opt.min_step_s));
  return steps;
}

StepAverage average_step(const ThrustStandLog& log, const ThrottleStep& step, const StepOptions& opt) {
  auto slice = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + long(step.begin), v.begin() + long(step.end));
  };
  const std::vector<double> t = slice(log.time_s);
  auto filtered = [&](const std::vector<double>& v) {
    return lowpass_zero_phase(resample_uniform(t, slice(v), step.t_begin, step.t_end, opt.resample_hz),
                              opt.resample_hz, opt.cutoff_hz);
  };
  const std::vector<double> fy = filtered(log.fy_N), fz = filtered(log.fz_N), cur = filtered(log.current_A),
                            volt = filtered(log.voltage_V), rpm = filtered(log.rpm);
  const std::size_t m = fy.size();
  std::size_t skip = std::size_t(std::llround(opt.trim_s * opt.resample_hz));
  if (2 * skip + 2 > m) skip = 0;  // only for steps shorter than the trim (min_step_s prevents this)
  double sT = 0, sT2 = 0, sI = 0, sV = 0, sR = 0, sP = 0, min_rpm = 1e300;
  std::size_t count = 0;
  for (std::size_t k = skip; k + skip < m; ++k, ++count) {
    const double thrust = std::hypot(fy[k], fz[k]);  // force along the filtered (fy, fz) direction
    sT += thrust;
    sT2 += thrust * thrust;
    sI += cur[k];
    sV += volt[k];
    sR += rpm[k];
    min_rpm = std::min(min_rpm, rpm[k]);
    sP += cur[k] * volt[k];
  }
  StepAverage a;
  a.log = log.file;
  a.throttle = step.throttle;
  const double c = double(count);
  a.thrust_N = sT / c;
  a.thrust_ripple_N = std::sqrt(std::max(0.0, sT2 / c - a.thrust_N * a.thrust_N));
  a.current_A = sI / c;
  a.voltage_V = sV / c;
  a.rpm = sR / c;
  a.min_rpm = min_rpm;
  a.power_W = sP / c;
  a.efficiency_N_per_W = a.power_W > 0 ? a.thrust_N / a.power_W : 0;
  a.duration_s = (c - 1) / opt.resample_hz;
  return a;
}

std::vector<StepAverage> average_steps(const ThrustStandLog& log, const StepOptions& opt) {
  std::vector<StepAverage> out;
  for (const ThrottleStep& s : split_throttle_steps(log, opt)) out.push_back(average_step(log, s, opt));
  return out;
}

}  // namespace momav::sizing
