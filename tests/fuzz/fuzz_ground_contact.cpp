// The `ground_contact:` section of an airframe file (sim/ground_contact.hpp).
// Accepted legs are 3 to 16 finite tips within 5 m, the constants finite and
// non-negative (stiffness positive).
// fuzz-sources: plant/ground_contact.cpp core/ground_geometry.cpp
// yaml-cpp costs about 1 us per input byte in this build, so inputs stay within
// 1 KB (the seeds of corpus/<name>/ fit).
// fuzz-args: -max_len=1024
#include <cmath>

#include "fuzz_support.hpp"
#include "plant/ground_contact.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<momav::plant::GroundContactParams> p;
  momav::fuzz::expect_value_or_input_error(
      [&] { p = momav::plant::parse_ground_contact(momav::fuzz::text(data, size), "fuzz.yaml"); });
  if (!p) return 0;
  MOMAV_FUZZ_CHECK(p->legs_m.size() >= 3 && p->legs_m.size() <= 16);
  for (const auto& leg : p->legs_m) MOMAV_FUZZ_CHECK(leg.allFinite() && leg.norm() <= 5);
  MOMAV_FUZZ_CHECK(std::isfinite(p->stiffness_N_m) && p->stiffness_N_m > 0);
  MOMAV_FUZZ_CHECK(std::isfinite(p->damping_N_s_m) && p->damping_N_s_m >= 0);
  MOMAV_FUZZ_CHECK(std::isfinite(p->friction) && p->friction >= 0);
  return 0;
}
