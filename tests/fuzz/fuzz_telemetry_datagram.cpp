// The telemetry datagram (flight/telemetry/telemetry_codec.hpp). decode_telemetry returns
// a frame or an error on any bytes; an accepted frame is valid (finite t_s,
// arm_count <= 6, allocator_status <= 2, NUL-terminated event text) and
// re-encodes to bytes that decode to the same frame (compared byte-exactly by
// encoding it a second time).
// fuzz-sources: flight/telemetry/telemetry_codec.cpp
#include <cmath>
#include <cstring>

#include "flight/telemetry/telemetry_codec.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace momav;
  using namespace momav::flight;
  if (size > 4096) return 0;
  const TelemetryDecoded d = decode_telemetry(data, size);
  MOMAV_FUZZ_CHECK(to_string(d.error) != nullptr);
  if (!d.ok()) return 0;
  const TelemetryFrame& f = d.frame;
  MOMAV_FUZZ_CHECK(d.version >= 1 && d.version <= kTelemetryVersion);
  MOMAV_FUZZ_CHECK(std::isfinite(f.t_s));
  MOMAV_FUZZ_CHECK(f.arm_count <= TelemetryFrame::kArms && f.allocator_status <= 2);
  MOMAV_FUZZ_CHECK(std::memchr(f.last_event.data(), 0, f.last_event.size()) != nullptr);
  MOMAV_FUZZ_CHECK(size >= kTelemetryFixedBytes && size <= kTelemetryMaxBytes);

  static std::uint8_t b1[kTelemetryMaxBytes], b2[kTelemetryMaxBytes];
  const std::size_t n1 = encode_telemetry(f, b1, sizeof b1);
  MOMAV_FUZZ_CHECK(n1 > 0);
  const TelemetryDecoded r = decode_telemetry(b1, n1);
  MOMAV_FUZZ_CHECK(r.ok() && r.version == kTelemetryVersion);
  const std::size_t n2 = encode_telemetry(r.frame, b2, sizeof b2);
  MOMAV_FUZZ_CHECK(n2 == n1 && std::memcmp(b1, b2, n1) == 0);
  MOMAV_FUZZ_CHECK(r.frame.sequence == f.sequence && r.frame.event_count == f.event_count);
  MOMAV_FUZZ_CHECK(std::memcmp(&r.frame.t_s, &f.t_s, sizeof f.t_s) == 0);
  MOMAV_FUZZ_CHECK(std::strcmp(r.frame.last_event.data(), f.last_event.data()) == 0);
  // A version-1 datagram is the encoder's own output, byte for byte.
  if (d.version == kTelemetryVersion) MOMAV_FUZZ_CHECK(n1 == size && std::memcmp(b1, data, size) == 0);
  return 0;
}
