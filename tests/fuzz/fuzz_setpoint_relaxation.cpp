// The `flight.setpoint_relaxation:` section of an airframe file
// (flight/setpoint_relaxation_config.cpp). Accepted settings are within the
// ranges the parser promises (docs/faults.md).
// fuzz-sources: flight/setpoint_relaxation_config.cpp
// yaml-cpp costs about 1 us per input byte in this build, so inputs stay within
// 1 KB (the seeds of corpus/<name>/ fit).
// fuzz-args: -max_len=1024
#include <cmath>

#include "flight/setpoint_relaxation.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool parsed = false;
  momav::flight::SetpointRelaxationConfig c;
  momav::fuzz::expect_value_or_input_error([&] {
    c = momav::flight::parse_setpoint_relaxation_config(momav::fuzz::text(data, size), "fuzz.yaml");
    parsed = true;
  });
  if (!parsed) return 0;
  MOMAV_FUZZ_CHECK(c.thrust_reserve >= 0 && c.thrust_reserve < 1);
  MOMAV_FUZZ_CHECK(c.bisection_steps >= 1 && c.bisection_steps <= 60);
  MOMAV_FUZZ_CHECK(c.checks_per_tick >= 1 && c.checks_per_tick <= momav::flight::SetpointRelaxation::kSphere);
  for (const double v : {c.max_rate_rad_s, c.check_period_s, c.land_rate_m_s, c.max_acceleration_m_s2,
                         c.touchdown_gap_m, c.touchdown_speed_m_s, c.touchdown_hold_s})
    MOMAV_FUZZ_CHECK(std::isfinite(v) && v > 0);
  return 0;
}
