// The hardware file (hardware/hardware_config.hpp, docs/flight.md).
// fuzz-sources: hardware/hardware_config.cpp
#include "fuzz_support.hpp"
#include "hardware/hardware_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::hw::parse_hardware_config(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
