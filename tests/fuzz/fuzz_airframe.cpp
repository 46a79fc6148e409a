// Airframe YAML files (core/airframe.hpp, docs/airframe-format.md).
// fuzz-sources: core/airframe_yaml.cpp core/airframe.cpp core/wrench_map.cpp
// yaml-cpp costs about 1 us per input byte in this build, so inputs stay within
// 1 KB: room for every field of the format (the seeds of corpus/<name>/ written
// for it, compact-* and section.yaml, fit; longer shipped files are cut there).
// fuzz-args: -max_len=1024
#include "core/airframe.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error([&] {
    const momav::core::Airframe a = momav::core::parse_airframe(momav::fuzz::text(data, size), "fuzz.yaml");
    MOMAV_FUZZ_CHECK(a.arm_count() >= 1 && a.arm_count() <= momav::core::kMaxArms);
  });
  return 0;
}
