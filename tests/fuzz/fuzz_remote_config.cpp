// The remote file (flight/remote_config.hpp, configs/remote/taranis.yaml).
// fuzz-sources: flight/remote_config.cpp hardware/serial_port.cpp
#include "flight/remote_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error(
      [&] { momav::parse_remote_config(momav::fuzz::text(data, size), "fuzz.yaml"); });
  return 0;
}
