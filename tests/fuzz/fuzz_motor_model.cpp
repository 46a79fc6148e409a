// Motor model files (sizing/motor_model.hpp, docs/sizing.md).
// fuzz-sources: sizing/motor_model_yaml.cpp sizing/motor_model.cpp sizing/monotone_cubic.cpp
// yaml-cpp costs about 1 us per input byte in this build, so inputs stay within
// 1 KB: room for every field of the format (the seeds of corpus/<name>/ written
// for it, compact-* and section.yaml, fit; longer shipped files are cut there).
// fuzz-args: -max_len=1024
#include "fuzz_support.hpp"
#include "sizing/motor_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::sizing::parse_motor_model(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
