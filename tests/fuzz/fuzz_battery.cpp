// Battery files (sizing/battery.hpp, docs/sizing.md).
// fuzz-sources: sizing/battery.cpp
#include "fuzz_support.hpp"
#include "sizing/battery.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::sizing::parse_battery(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
