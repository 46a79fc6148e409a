#include "sizing/motor_fit.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <fmt/format.h>

namespace momav::sizing {

std::vector<StepAverage> stand_steps(const std::vector<std::string>& logs, const MotorFitOptions& opt,
                                     std::vector<std::string>* warnings) {
  std::vector<StepAverage> all;
  for (const auto& path : logs) {
    const ThrustStandLog log = read_thrust_stand_log(path);
    if (warnings && log.dropped_lines > 0)
      warnings->push_back(fmt::format("{}: {} lines with NaN/inf/empty values dropped (first at line {})", path,
                                      log.dropped_lines, log.first_dropped_line));
    std::vector<StepAverage> s = average_steps(log, opt.steps);
    flag_unreliable_steps(s, opt.reliability);
    if (opt.voltage_V)
      for (auto& st : s) {
        st.power_W = st.current_A * *opt.voltage_V;
        st.efficiency_N_per_W = st.power_W > 0 ? st.thrust_N / st.power_W : 0;
      }
    all.insert(all.end(), s.begin(), s.end());
  }
  return all;
}


MotorModel fit_motor_model(const std::vector<StepAverage>& steps, const MotorFitOptions& opt) {
  // Reliable steps by throttle; repeated throttles (several runs) averaged.
  std::map<long, std::array<double, 5>> by_u;  // key: throttle in 1e-4; sum u, T, I, V, count
  for (const auto& s : steps)
    if (s.reliable) {
      auto& a = by_u[std::lround(s.throttle * 1e4)];
      a[0] += s.throttle, a[1] += s.thrust_N, a[2] += s.current_A, a[3] += s.voltage_V, a[4] += 1;
    }
  std::vector<double> u, T, I;
  double voltage = 0;
  for (const auto& [key, a] : by_u) {
    u.push_back(a[0] / a[4]);
    T.push_back(a[1] / a[4]);
    I.push_back(a[2] / a[4]);
    voltage += a[3] / a[4];
  }
  const std::string who = "motor fit";
  if (u.size() < 4)
    throw InputError(who, "steps",
                     fmt::format("only {} reliable throttle steps (of {}); at least 4 are needed", u.size(),
                                 steps.size()));
  voltage = opt.voltage_V ? *opt.voltage_V : voltage / double(u.size());
  MotorModel m(opt.name, voltage, u, T, I, who);
  // Leave-one-out error of the interior points.
  double eT = 0, eI = 0;
  for (std::size_t k = 1; k + 1 < u.size(); ++k) {
    auto drop = [k](std::vector<double> v) { v.erase(v.begin() + long(k)); return v; };
    eT += std::pow(MonotoneCubic(drop(u), drop(T))(u[k]) - T[k], 2);
    eI += std::pow(MonotoneCubic(drop(T), drop(I))(T[k]) - I[k], 2);
  }
  m.fit_rms_thrust_N = std::sqrt(eT / double(u.size() - 2));
  m.fit_rms_current_A = std::sqrt(eI / double(u.size() - 2));
  for (const auto& s : steps)
    m.steps.push_back({s.throttle, s.thrust_N, s.current_A, s.voltage_V, s.rpm, s.power_W, s.reliable, s.reason});
  return m;
}

}  // namespace momav::sizing

#include <filesystem>

namespace momav::sizing {
MotorModel motor_from_file(const std::string& path, MotorFitOptions opt) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return load_motor_model(path);
  opt.name = std::filesystem::path(path).stem().string();
  MotorModel m = fit_motor_model(stand_steps({path}, opt), opt);
  m.fitted_from = {path};
  return m;
}
}  // namespace momav::sizing
