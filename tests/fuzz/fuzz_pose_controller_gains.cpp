// The `pose_controller:` section of airframe files (flight/pose_controller.hpp).
// fuzz-sources: flight/pose_controller.cpp
#include "flight/pose_controller.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::parse_pose_controller_gains(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
