// Set-point CSV files of `momav fly --setpoints` (flight/setpoint_source.hpp),
// and sampling the parsed trajectory: every set-point is finite, with a unit quaternion.
// fuzz-sources: flight/setpoint_source.cpp flight/pose_controller.cpp
#include <cmath>

#include "flight/setpoint_source.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error([&] {
    const auto f = momav::flight::SetpointFile::from_text(momav::fuzz::text(data, size), "fuzz.csv");
    const double T = f.duration_s();
    for (double t : {-1.0, 0.0, 0.5 * T, T, T + 1.0}) {
      const momav::flight::Setpoint s = f.at(t);
      MOMAV_FUZZ_CHECK(std::abs(s.orientation.norm() - 1.0) < 1e-6);
      MOMAV_FUZZ_CHECK(s.position_m.allFinite() && s.velocity_m_s.allFinite());
      MOMAV_FUZZ_CHECK(s.angular_velocity_rad_s.allFinite() && s.rpy_deg.allFinite());
    }
  });
  return 0;
}
