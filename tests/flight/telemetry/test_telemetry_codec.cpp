// The telemetry datagram (docs/monitor.md): the documented byte layout, a
// lossless round trip, and rejection of everything that is not a whole
// datagram of a known version (truncated, padded, wrong version, random bytes).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "flight/telemetry/telemetry_codec.hpp"

using namespace momav;
using namespace momav::flight;

namespace {

TelemetryFrame sample_frame() {
  TelemetryFrame f;
  f.sequence = 0x01020304;
  f.sender_dropped = 7;
  f.t_s = 12.5;
  f.arm_state = 1;
  f.fault = 3;
  f.radio_link = 2;
  f.allocator_status = 1;
  f.iterations = 9;
  f.arm_count = 6;
  f.event_count = 0x0203;
  float v = 0.25f;
  auto fill = [&](auto& a) {
    for (auto& x : a) x = (v += 1.0f);
  };
  fill(f.position_m);
  fill(f.orientation_wxyz);
  fill(f.setpoint_position_m);
  fill(f.setpoint_orientation_wxyz);
  f.position_error_mm = -3.5f;
  f.orientation_error_deg = 0.125f;
  fill(f.force_world_N);
  fill(f.torque_world_Nm);
  fill(f.throttle);
  fill(f.arm_setpoint_rad);
  fill(f.arm_angle_rad);
  fill(f.current_A);
  fill(f.rpm);
  f.voltage_V = 24.75f;
  f.compute_us = 3.0f;
  std::snprintf(f.last_event.data(), f.last_event.size(), "t=1.000 s: armed");
  f.radio_link_quality_pct = 87;
  f.session_id = 0x0123456789abcdefULL;
  return f;
}

std::vector<std::uint8_t> encode(const TelemetryFrame& f) {
  std::vector<std::uint8_t> b(kTelemetryMaxBytes);
  b.resize(encode_telemetry(f, b.data(), b.size()));
  return b;
}

float f32_at(const std::vector<std::uint8_t>& b, std::size_t off) {
  float v;
  std::memcpy(&v, &b[off], 4);  // the test machine is little-endian, like the wire
  return v;
}

}  // namespace

TEST(TelemetryCodec, DocumentedLayout) {
  const TelemetryFrame f = sample_frame();
  const auto b = encode(f);
  // docs/monitor.md: 249 fixed bytes + the event text + arms 6-11 (120 bytes) + the link quality + the session.
  const std::size_t len = std::strlen("t=1.000 s: armed");
  ASSERT_EQ(b.size(), 249u + len + 120u + 1u + 8u);
  EXPECT_EQ(std::memcmp(b.data(), "MTLM", 4), 0);
  EXPECT_EQ(b[4], 3);  // version 3, little-endian u16
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6] | b[7] << 8, int(b.size()));
  EXPECT_EQ(b[8], 0x04);  // sequence
  EXPECT_EQ(b[11], 0x01);
  EXPECT_EQ(b[12], 7);  // sender_dropped
  double t;
  std::memcpy(&t, &b[16], 8);
  EXPECT_EQ(t, 12.5);
  EXPECT_EQ(b[24], 1);  // arm_state
  EXPECT_EQ(b[25], 3);  // fault
  EXPECT_EQ(b[26], 2);  // radio_link
  EXPECT_EQ(b[27], 1);  // allocator_status
  EXPECT_EQ(b[28], 9);  // iterations
  EXPECT_EQ(b[29], 6);  // arm_count
  EXPECT_EQ(b[30], 0x03);  // event_count
  EXPECT_EQ(b[31], 0x02);
  EXPECT_EQ(f32_at(b, 32), f.position_m[0]);
  EXPECT_EQ(f32_at(b, 44), f.orientation_wxyz[0]);
  EXPECT_EQ(f32_at(b, 60), f.setpoint_position_m[0]);
  EXPECT_EQ(f32_at(b, 72), f.setpoint_orientation_wxyz[0]);
  EXPECT_EQ(f32_at(b, 88), -3.5f);
  EXPECT_EQ(f32_at(b, 92), 0.125f);
  EXPECT_EQ(f32_at(b, 96), f.force_world_N[0]);
  EXPECT_EQ(f32_at(b, 108), f.torque_world_Nm[0]);
  EXPECT_EQ(f32_at(b, 120), f.throttle[0]);
  EXPECT_EQ(f32_at(b, 144), f.arm_setpoint_rad[0]);
  EXPECT_EQ(f32_at(b, 168), f.arm_angle_rad[0]);
  EXPECT_EQ(f32_at(b, 192), f.current_A[0]);
  EXPECT_EQ(f32_at(b, 216), f.rpm[0]);
  EXPECT_EQ(f32_at(b, 240), 24.75f);
  EXPECT_EQ(f32_at(b, 244), 3.0f);
  EXPECT_EQ(b[248], std::strlen("t=1.000 s: armed"));
  EXPECT_EQ(std::memcmp(&b[249], "t=1.000 s: armed", b[248]), 0);
  EXPECT_EQ(b[249 + len + 120], 87);  // radio link quality, %
  // Version 3: the session id, little-endian u64, last.
  const std::uint8_t session[8] = {0xef, 0xcd, 0xab, 0x89, 0x67, 0x45, 0x23, 0x01};
  EXPECT_EQ(std::memcmp(&b[249 + len + 121], session, 8), 0);
  // Version 2's tail: arms 6-11 of throttle, arm_setpoint_rad, arm_angle_rad, current_A, rpm.
  const std::size_t tail = 249 + len;
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(f32_at(b, tail + 4 * k), f.throttle[6 + k]) << k;
    EXPECT_EQ(f32_at(b, tail + 24 + 4 * k), f.arm_setpoint_rad[6 + k]) << k;
    EXPECT_EQ(f32_at(b, tail + 48 + 4 * k), f.arm_angle_rad[6 + k]) << k;
    EXPECT_EQ(f32_at(b, tail + 72 + 4 * k), f.current_A[6 + k]) << k;
    EXPECT_EQ(f32_at(b, tail + 96 + 4 * k), f.rpm[6 + k]) << k;
  }
}

// A version-1 datagram (six arms, docs/monitor.md's layout without the tail),
// as older senders send it, still decodes; arms 6-11 stay 0.
TEST(TelemetryCodec, VersionOneDatagramsOfSixArmsStillDecode) {
  const TelemetryFrame f = sample_frame();
  const std::size_t len = std::strlen("t=1.000 s: armed");
  std::vector<std::uint8_t> v1 = encode(f);
  v1.resize(249 + len);  // drop the version-2 tail
  v1[4] = 1;
  v1[6] = std::uint8_t(v1.size() & 0xFF);
  v1[7] = std::uint8_t(v1.size() >> 8);
  const TelemetryDecoded d = decode_telemetry(v1.data(), v1.size());
  ASSERT_TRUE(d.ok()) << to_string(d.error);
  EXPECT_EQ(d.version, 1);
  EXPECT_EQ(d.frame.radio_link_quality_pct, -1);
  EXPECT_EQ(d.frame.arm_count, 6);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(d.frame.throttle[std::size_t(k)], f.throttle[std::size_t(k)]);
  for (int k = 6; k < 12; ++k) EXPECT_EQ(d.frame.throttle[std::size_t(k)], 0.0f);
  EXPECT_STREQ(d.frame.last_event.data(), "t=1.000 s: armed");
  // Version 1 has no room for more than six arms.
  v1[29] = 8;
  EXPECT_EQ(decode_telemetry(v1.data(), v1.size()).error, TelemetryError::BadField);
}

// A version-2 datagram (no session id) as senders before version 3 send it: session 0.
TEST(TelemetryCodec, VersionTwoDatagramsWithoutSessionStillDecode) {
  const TelemetryFrame f = sample_frame();
  std::vector<std::uint8_t> v2 = encode(f);
  v2.resize(v2.size() - 8);  // drop the session id
  v2[4] = 2;
  v2[6] = std::uint8_t(v2.size() & 0xFF);
  v2[7] = std::uint8_t(v2.size() >> 8);
  const TelemetryDecoded d = decode_telemetry(v2.data(), v2.size());
  ASSERT_TRUE(d.ok()) << to_string(d.error);
  EXPECT_EQ(d.version, 2);
  EXPECT_EQ(d.frame.session_id, 0u);
  EXPECT_EQ(d.frame.radio_link_quality_pct, 87);
  EXPECT_EQ(d.frame.throttle, f.throttle);
  // The same bytes claiming version 3 are 8 bytes short.
  v2[4] = 3;
  EXPECT_EQ(decode_telemetry(v2.data(), v2.size()).error, TelemetryError::BadLength);
}

TEST(TelemetryCodec, SessionIdsPrintAndParseAsHex) {
  EXPECT_EQ(format_session_id(0x0123456789abcdefULL), "0123456789abcdef");
  std::uint64_t id = 0;
  ASSERT_TRUE(parse_session_id("0123456789ABCDEF", id));
  EXPECT_EQ(id, 0x0123456789abcdefULL);
  ASSERT_TRUE(parse_session_id("0x2a", id));
  EXPECT_EQ(id, 42u);
  for (const char* bad : {"", "0x", "0", "12345678901234567", "xyz", "12 3", "-1"}) EXPECT_FALSE(parse_session_id(bad, id)) << bad;
}

TEST(TelemetryCodec, TwelveArmsRoundTrip) {
  TelemetryFrame f = sample_frame();
  f.arm_count = 12;
  const auto b = encode(f);
  const TelemetryDecoded d = decode_telemetry(b.data(), b.size());
  ASSERT_TRUE(d.ok()) << to_string(d.error);
  EXPECT_EQ(d.frame.arm_count, 12);
  EXPECT_EQ(d.frame.rpm, f.rpm);
  EXPECT_EQ(d.frame.throttle[11], f.throttle[11]);
}

TEST(TelemetryCodec, RoundTripIsLossless) {
  const TelemetryFrame f = sample_frame();
  const auto b = encode(f);
  const TelemetryDecoded d = decode_telemetry(b.data(), b.size());
  ASSERT_TRUE(d.ok()) << to_string(d.error);
  EXPECT_EQ(d.version, 3);
  const TelemetryFrame& g = d.frame;
  EXPECT_EQ(g.session_id, f.session_id);
  EXPECT_EQ(g.radio_link_quality_pct, f.radio_link_quality_pct);
  EXPECT_EQ(g.sequence, f.sequence);
  EXPECT_EQ(g.sender_dropped, f.sender_dropped);
  EXPECT_EQ(g.t_s, f.t_s);
  EXPECT_EQ(g.arm_state, f.arm_state);
  EXPECT_EQ(g.fault, f.fault);
  EXPECT_EQ(g.radio_link, f.radio_link);
  EXPECT_EQ(g.allocator_status, f.allocator_status);
  EXPECT_EQ(g.iterations, f.iterations);
  EXPECT_EQ(g.arm_count, f.arm_count);
  EXPECT_EQ(g.event_count, f.event_count);
  EXPECT_EQ(g.position_m, f.position_m);
  EXPECT_EQ(g.orientation_wxyz, f.orientation_wxyz);
  EXPECT_EQ(g.setpoint_position_m, f.setpoint_position_m);
  EXPECT_EQ(g.setpoint_orientation_wxyz, f.setpoint_orientation_wxyz);
  EXPECT_EQ(g.position_error_mm, f.position_error_mm);
  EXPECT_EQ(g.orientation_error_deg, f.orientation_error_deg);
  EXPECT_EQ(g.force_world_N, f.force_world_N);
  EXPECT_EQ(g.torque_world_Nm, f.torque_world_Nm);
  EXPECT_EQ(g.throttle, f.throttle);
  EXPECT_EQ(g.arm_setpoint_rad, f.arm_setpoint_rad);
  EXPECT_EQ(g.arm_angle_rad, f.arm_angle_rad);
  EXPECT_EQ(g.current_A, f.current_A);
  EXPECT_EQ(g.rpm, f.rpm);
  EXPECT_EQ(g.voltage_V, f.voltage_V);
  EXPECT_EQ(g.compute_us, f.compute_us);
  EXPECT_STREQ(g.last_event.data(), f.last_event.data());
}

TEST(TelemetryCodec, LongestEventTextIsCutAndStillRoundTrips) {
  TelemetryFrame f = sample_frame();
  std::memset(f.last_event.data(), 'x', f.last_event.size());  // no NUL at all
  const auto b = encode(f);
  EXPECT_EQ(b.size(), kTelemetryMaxBytes);
  const TelemetryDecoded d = decode_telemetry(b.data(), b.size());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(std::strlen(d.frame.last_event.data()), std::size_t(TelemetryFrame::kMaxEventChars - 1));
  std::uint8_t small[100];
  EXPECT_EQ(encode_telemetry(f, small, sizeof small), 0u);  // too small a buffer: nothing written
}

TEST(TelemetryCodec, RejectsEveryTruncationAndPadding) {
  const auto b = encode(sample_frame());
  for (std::size_t n = 0; n < b.size(); ++n) {
    const TelemetryDecoded d = decode_telemetry(b.data(), n);
    EXPECT_FALSE(d.ok()) << n;
    EXPECT_EQ(d.error, n < 8 ? TelemetryError::Foreign : TelemetryError::BadLength) << n;
  }
  auto padded = b;
  padded.push_back(0);
  EXPECT_EQ(decode_telemetry(padded.data(), padded.size()).error, TelemetryError::BadLength);
  EXPECT_EQ(decode_telemetry(nullptr, 300).error, TelemetryError::Foreign);
}

TEST(TelemetryCodec, RejectsWrongVersionAndForeignMagic) {
  auto b = encode(sample_frame());
  for (int v : {0, 4, 255, 0x0100}) {
    auto w = b;
    w[4] = std::uint8_t(v & 0xFF);
    w[5] = std::uint8_t(v >> 8);
    const TelemetryDecoded d = decode_telemetry(w.data(), w.size());
    EXPECT_EQ(d.error, TelemetryError::WrongVersion) << v;
    EXPECT_EQ(d.version, v);
  }
  auto m = b;
  std::memcpy(m.data(), "MPOS", 4);  // the pose datagram's magic
  EXPECT_EQ(decode_telemetry(m.data(), m.size()).error, TelemetryError::Foreign);
}

TEST(TelemetryCodec, RejectsOutOfRangeFields) {
  const auto good = encode(sample_frame());
  auto b = good;
  b[29] = 13;  // arm_count > 12
  EXPECT_EQ(decode_telemetry(b.data(), b.size()).error, TelemetryError::BadField);
  b = good;
  b[27] = 3;  // allocator_status
  EXPECT_EQ(decode_telemetry(b.data(), b.size()).error, TelemetryError::BadField);
  b = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&b[16], &nan, 8);  // t_s
  EXPECT_EQ(decode_telemetry(b.data(), b.size()).error, TelemetryError::BadField);
  // An event length of 200 with a matching total length: the text is too long.
  std::vector<std::uint8_t> big(249 + 200, 'y');
  std::memcpy(big.data(), good.data(), 249);
  big[6] = std::uint8_t(big.size() & 0xFF);
  big[7] = std::uint8_t(big.size() >> 8);
  big[248] = 200;
  EXPECT_EQ(decode_telemetry(big.data(), big.size()).error, TelemetryError::BadField);
  // Event length disagreeing with the datagram length.
  b = good;
  b[248] = std::uint8_t(b[248] + 1);
  EXPECT_EQ(decode_telemetry(b.data(), b.size()).error, TelemetryError::BadLength);
}

TEST(TelemetryCodec, RandomBytesAndBitFlipsNeverDecodeAsSomethingElse) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> len(0, 600);
  int accepted = 0;
  for (int k = 0; k < 20000; ++k) {
    std::vector<std::uint8_t> b(std::size_t(len(rng)));
    for (auto& x : b) x = std::uint8_t(byte(rng));
    if (k % 2 == 0 && b.size() >= 8) {  // half of them with a valid header, to reach the field checks
      std::memcpy(b.data(), "MTLM", 4);
      b[4] = 1;
      b[5] = 0;
      b[6] = std::uint8_t(b.size() & 0xFF);
      b[7] = std::uint8_t(b.size() >> 8);
    }
    const TelemetryDecoded d = decode_telemetry(b.data(), b.size());
    if (d.ok()) {
      ++accepted;
      // Accepted only when the whole structure is consistent.
      EXPECT_EQ(b.size(), 249u + b[248]);
      EXPECT_LE(d.frame.arm_count, 6);
      EXPECT_LE(d.frame.allocator_status, 2);
    }
  }
  // A random body passes the event-length, arm-count and status checks with odds ~1e-6 per datagram.
  EXPECT_EQ(accepted, 0);
  // A single flipped bit in the header is always caught.
  const auto good = encode(sample_frame());
  for (int bit = 0; bit < 64; ++bit) {
    auto b = good;
    b[std::size_t(bit / 8)] ^= std::uint8_t(1u << (bit % 8));
    EXPECT_FALSE(decode_telemetry(b.data(), b.size()).ok()) << bit;
  }
}

TEST(TelemetryCodec, LinkQualityNotReportedTravelsAs255) {
  TelemetryFrame f = sample_frame();
  // Not reported travels as 255 and comes back as -1; 0 (link lost) as 0.
  for (int lq : {-1, 0, 100}) {
    f.radio_link_quality_pct = std::int16_t(lq);
    const auto b = encode(f);
    EXPECT_EQ(b[b.size() - 9], lq < 0 ? 255 : lq);  // before the 8-byte session id
    EXPECT_EQ(decode_telemetry(b.data(), b.size()).frame.radio_link_quality_pct, lq);
  }
}
