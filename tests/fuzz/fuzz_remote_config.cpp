// The remote file (flight/operator/remote_config.hpp, configs/remote/taranis.yaml).
// fuzz-sources: flight/operator/remote_config.cpp hardware/serial_port.cpp hardware/radio_stream.cpp hardware/sbus_decoder.cpp hardware/crsf_decoder.cpp
// yaml-cpp costs about 1 us per input byte in this build, so inputs stay within
// 1 KB: room for every field of the format (the seeds of corpus/<name>/ written
// for it, compact-* and section.yaml, fit; longer shipped files are cut there).
// fuzz-args: -max_len=1024
#include "flight/operator/remote_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::flight::parse_remote_config(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
