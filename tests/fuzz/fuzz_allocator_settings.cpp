// Allocator settings files (flight/allocator_settings.hpp, docs/allocator.md).
// fuzz-sources: flight/allocator_settings.cpp
#include "flight/allocator_settings.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::parse_allocator_settings(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
