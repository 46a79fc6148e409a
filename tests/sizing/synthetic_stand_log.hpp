#pragma once
// Synthetic thrust-stand logs with known parameters, in the column format of
// ../shared/reference/thrust-stand/README.md: throttle steps, the arm turning
// the thrust through the sensor's y-z plane (2 revolutions per step), a
// vibration tone and white noise on the forces, jittered time stamps with
// duplicates, gaps between steps.
#include <cmath>
#include <functional>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace momav::test {

struct SyntheticStand {
  std::function<double(double)> thrust_of_throttle = [](double u) { return 22.0 * u * u + 2.0 * u; };
  std::function<double(double)> current_of_thrust = [](double T) { return 0.12 * std::pow(T, 1.6); };
  double voltage_V = 23.1, volt_drop_per_A = 0.04;
  double rpm_per_sqrt_N = 3300;
  std::vector<double> throttles = {0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75, 0.80};
  double step_s = 34.0, gap_s = 1.2, rate_hz = 97.0;
  double vibration_N = 5.0, vibration_hz = 23.0, noise_N = 1.0;
  unsigned seed = 7;

  std::string csv() const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> jitter(0.0, 1.0);
    std::ostringstream o;
    o << "com_ts,srv_pos,srv_setp,srv_volt,esc_setp,esc_volt,esc_curr,esc_rpm,bota_fx,bota_fy,bota_fz,bota_mx,bota_my,"
         "bota_mz\n";
    o.setf(std::ios::fixed);
    double t = 13.0;
    for (std::size_t s = 0; s < throttles.size(); ++s) {
      const double u = throttles[s], T = thrust_of_throttle(u), I = current_of_thrust(T);
      const double V = voltage_V - volt_drop_per_A * I, rpm = rpm_per_sqrt_N * std::sqrt(T);
      const double t0 = t;
      while (t < t0 + step_s) {
        const double phase = 2 * M_PI * 2 * (t - t0) / 32.0;  // 2 revolutions in 32 s
        const double vib = vibration_N * std::sin(2 * M_PI * vibration_hz * t);
        const double fy = T * std::cos(phase) + vib + noise_N * noise(rng);
        const double fz = T * std::sin(phase) - 0.7 * vib + noise_N * noise(rng);
        o.precision(3);
        o << t << "," << phase << ",0.000,0.1," << std::setprecision(2) << u << "," << V + 0.02 * noise(rng) << ","
          << I * (1 + 0.01 * noise(rng)) << "," << std::setprecision(0) << rpm + 20 * noise(rng) << ","
          << std::setprecision(3) << noise(rng) << "," << fy << "," << fz << ",0.0,0.0,0.0\n";
        const double r = jitter(rng);
        t += r < 0.2 ? 0.0 : (0.8 + 0.4 * jitter(rng)) / rate_hz;  // some duplicate time stamps
      }
      t += gap_s;
    }
    return o.str();
  }
};

}  // namespace momav::test
