// Telemetry datagrams found by fuzz_telemetry_datagram: an event text holding
// a NUL byte decoded to a shorter text than the datagram carried (the encoder
// never sends one), so decode(encode(decode(x))) differed from decode(x). Such
// a datagram is now BadField, as the decoder's contract says for bad text.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "flight/telemetry/telemetry_codec.hpp"
#include "fuzz_regressions.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
std::vector<std::uint8_t> with_event(const char* text) {
  TelemetryFrame f;
  f.sequence = 5;
  std::strncpy(f.last_event.data(), text, f.last_event.size() - 1);
  std::vector<std::uint8_t> b(kTelemetryMaxBytes);
  b.resize(encode_telemetry(f, b.data(), b.size()));
  return b;
}
}  // namespace

TEST(TelemetryCodecMalformedInput, EventTextWithANulIsBadField) {
  auto b = with_event("armed");
  // Documented layout: the text follows the fixed part, then version 2's arms 6-11 and link-quality byte.
  ASSERT_EQ(b.size(), kTelemetryFixedBytes + 5 + kTelemetryTailBytes);
  ASSERT_TRUE(decode_telemetry(b.data(), b.size()).ok());
  for (std::size_t k = kTelemetryFixedBytes; k < kTelemetryFixedBytes + 5; ++k) {
    auto w = b;
    w[k] = 0;
    EXPECT_EQ(decode_telemetry(w.data(), w.size()).error, TelemetryError::BadField) << k;
  }
}

TEST(TelemetryCodecMalformedInput, KeptFuzzInputsAreRejectedOrRoundTrip) {
  const auto inputs = test::fuzz_regression_inputs("telemetry_datagram");
  EXPECT_GE(inputs.size(), 1u);
  for (const std::string& s : inputs) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
    const TelemetryDecoded d = decode_telemetry(p, s.size());
    if (!d.ok() || d.version != kTelemetryVersion) continue;  // older versions re-encode as the current one
    std::vector<std::uint8_t> b(kTelemetryMaxBytes);
    b.resize(encode_telemetry(d.frame, b.data(), b.size()));
    EXPECT_EQ(b, std::vector<std::uint8_t>(p, p + s.size()));
  }
  // The kept one (a one-byte event text "\0"):
  bool saw = false;
  for (const std::string& s : inputs)
    if (s.size() == kTelemetryFixedBytes + 1 && s.back() == '\0') {
      saw = true;
      EXPECT_EQ(decode_telemetry(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()).error,
                TelemetryError::BadField);
    }
  EXPECT_TRUE(saw);
}
