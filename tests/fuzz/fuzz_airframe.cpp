// Airframe YAML files (core/airframe.hpp, docs/airframe-format.md).
// fuzz-sources: core/airframe_yaml.cpp core/airframe.cpp core/wrench_map.cpp
#include "core/airframe.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error([&] {
    const momav::Airframe a = momav::parse_airframe(momav::fuzz::text(data, size), "fuzz.yaml");
    MOMAV_FUZZ_CHECK(a.arm_count() >= 1 && a.arm_count() <= momav::kMaxArms);
  });
  return 0;
}
