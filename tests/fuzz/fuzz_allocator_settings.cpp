// Allocator settings files (flight/allocation/allocator_settings.hpp, docs/allocator.md).
// fuzz-sources: flight/allocation/allocator_settings.cpp
// yaml-cpp costs about 1 us per input byte in this build, so inputs stay within
// 1 KB: room for every field of the format (the seeds of corpus/<name>/ written
// for it, compact-* and section.yaml, fit; longer shipped files are cut there).
// fuzz-args: -max_len=1024
#include "flight/allocation/allocator_settings.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::flight::parse_allocator_settings(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
