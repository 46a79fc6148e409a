// SBUS frames: byte-exact encoding (hand-computed bytes and an independent
// bit-string packing), flags, and the stream decoder's resynchronisation.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "hardware/sbus_decoder.hpp"

using namespace momav::hw;

namespace {
// Independent reference: the 176 channel bits as a '0'/'1' string, LSB of
// channel 0 first, then packed LSB-first into 22 bytes.
SbusBytes reference_frame(const std::array<std::uint16_t, 16>& ch, std::uint8_t flags) {
  std::string bits;
  for (int c = 0; c < 16; ++c)
    for (int k = 0; k < 11; ++k) bits += ((ch[c] >> k) & 1) ? '1' : '0';
  SbusBytes b{};
  b[0] = 0x0F;
  for (int i = 0; i < 22; ++i) {
    int v = 0;
    for (int k = 7; k >= 0; --k) v = v * 2 + (bits[std::size_t(8 * i + k)] == '1');
    b[1 + i] = std::uint8_t(v);
  }
  b[23] = flags;
  b[24] = 0x00;
  return b;
}
}  // namespace

TEST(SbusFrame, HandComputedBytes) {
  SbusFrame f;
  f.channels[0] = 0x7FF;
  SbusBytes b = encode_sbus_frame(f);
  EXPECT_EQ(b[0], 0x0F);
  EXPECT_EQ(b[1], 0xFF);
  EXPECT_EQ(b[2], 0x07);
  for (int i = 3; i < 25; ++i) EXPECT_EQ(b[i], 0) << i;

  f = SbusFrame{};
  f.channels[1] = 0x7FF;  // bits 11..21
  b = encode_sbus_frame(f);
  EXPECT_EQ(b[1], 0x00);
  EXPECT_EQ(b[2], 0xF8);
  EXPECT_EQ(b[3], 0x3F);
  EXPECT_EQ(b[4], 0x00);

  f = SbusFrame{};
  f.channels[15] = 0x7FF;  // bits 165..175
  b = encode_sbus_frame(f);
  EXPECT_EQ(b[21], 0xE0);
  EXPECT_EQ(b[22], 0xFF);
  for (int i = 1; i < 21; ++i) EXPECT_EQ(b[i], 0) << i;

  f = SbusFrame{};
  f.channels[0] = 0x400;  // bit 10 -> byte 2 bit 2
  f.ch17 = true;
  f.failsafe = true;
  b = encode_sbus_frame(f);
  EXPECT_EQ(b[1], 0x00);
  EXPECT_EQ(b[2], 0x04);
  EXPECT_EQ(b[23], 0x09);
  EXPECT_EQ(b[24], 0x00);
}

TEST(SbusFrame, MatchesBitStringReferenceAndRoundTrips) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    SbusFrame f;
    for (auto& c : f.channels) c = std::uint16_t(rng() % 2048);
    const std::uint8_t flags = std::uint8_t(rng() % 16);
    f.ch17 = flags & 1;
    f.ch18 = flags & 2;
    f.frame_lost = flags & 4;
    f.failsafe = flags & 8;
    const SbusBytes b = encode_sbus_frame(f);
    EXPECT_EQ(b, reference_frame(f.channels, flags));
    SbusFrame back;
    ASSERT_TRUE(decode_sbus_frame(b.data(), back));
    EXPECT_EQ(back, f);
  }
}

TEST(SbusFrame, EachFlagBit) {
  const char* names[] = {"ch17", "ch18", "frame_lost", "failsafe"};
  for (int bit = 0; bit < 4; ++bit) {
    SbusBytes b = reference_frame({}, std::uint8_t(1 << bit));
    SbusFrame f;
    ASSERT_TRUE(decode_sbus_frame(b.data(), f));
    EXPECT_EQ(f.ch17, bit == 0) << names[bit];
    EXPECT_EQ(f.ch18, bit == 1) << names[bit];
    EXPECT_EQ(f.frame_lost, bit == 2) << names[bit];
    EXPECT_EQ(f.failsafe, bit == 3) << names[bit];
  }
}

TEST(SbusFrame, BadHeaderOrFooterIsRejected) {
  SbusBytes b = encode_sbus_frame({});
  SbusFrame f;
  b[24] = 0x04;
  EXPECT_FALSE(decode_sbus_frame(b.data(), f));
  b[24] = 0x00;
  b[0] = 0x0E;
  EXPECT_FALSE(decode_sbus_frame(b.data(), f));
}

TEST(SbusNormalise, ReferenceFormulaAndClamp) {
  // (raw - 175) / (2000 - 2 * 175)
  EXPECT_DOUBLE_EQ(normalise_sbus(175), 0.0);
  EXPECT_DOUBLE_EQ(normalise_sbus(1000), 825.0 / 1650.0);
  EXPECT_DOUBLE_EQ(normalise_sbus(1825), 1.0);
  EXPECT_DOUBLE_EQ(normalise_sbus(0), 0.0);
  EXPECT_DOUBLE_EQ(normalise_sbus(2047), 1.0);
}

namespace {
SbusFrame numbered(int k) {
  SbusFrame f;
  for (int c = 0; c < 16; ++c) f.channels[c] = std::uint16_t((100 * k + 37 * c) % 2048);
  f.frame_lost = k % 3 == 0;
  return f;
}
}  // namespace

TEST(SbusDecoder, SplitFramesGarbageAndPartialFrames) {
  std::vector<std::uint8_t> stream;
  std::vector<SbusFrame> sent;
  auto add = [&](const SbusFrame& f) {
    const SbusBytes b = encode_sbus_frame(f);
    stream.insert(stream.end(), b.begin(), b.end());
    sent.push_back(f);
  };
  // Garbage before the first frame, including 0x0F bytes that are not headers.
  for (std::uint8_t g : {0x12, 0x0F, 0x33, 0x0F, 0x00, 0xFF}) stream.push_back(g);
  add(numbered(1));
  add(numbered(2));
  // A partial frame (a receiver glitch): header and 10 bytes, then a whole frame.
  const SbusBytes partial = encode_sbus_frame(numbered(99));
  stream.insert(stream.end(), partial.begin(), partial.begin() + 11);
  add(numbered(3));
  // Garbage between frames.
  for (int k = 0; k < 40; ++k) stream.push_back(std::uint8_t(0xA5 ^ k));
  add(numbered(4));
  add(numbered(5));

  // Fed in chunks of every size from 1 to 30 bytes: same frames, same order.
  for (std::size_t chunk = 1; chunk <= 30; ++chunk) {
    SbusDecoder d;
    std::vector<SbusFrame> got;
    d.set_callback([](const SbusFrame& f, void* u) { static_cast<std::vector<SbusFrame>*>(u)->push_back(f); }, &got);
    for (std::size_t i = 0; i < stream.size(); i += chunk)
      d.push(stream.data() + i, std::min(chunk, stream.size() - i));
    ASSERT_EQ(got.size(), sent.size()) << "chunk " << chunk;
    for (std::size_t k = 0; k < sent.size(); ++k) EXPECT_EQ(got[k], sent[k]) << "chunk " << chunk << " frame " << k;
    EXPECT_EQ(d.frames(), long(sent.size()));
    EXPECT_EQ(d.last_frame(), sent.back());
    // Exactly the 6 + 11 + 40 bytes that were not part of a sent frame.
    EXPECT_EQ(d.discarded_bytes(), 6 + 11 + 40) << "chunk " << chunk;
  }
}

TEST(SbusDecoder, PurelyRandomBytesGiveFewFramesAndNeverCrash) {
  std::mt19937 rng(3);
  SbusDecoder d;
  std::vector<std::uint8_t> junk(100000);
  for (auto& b : junk) b = std::uint8_t(rng());
  d.push(junk.data(), junk.size());
  // A false frame needs 0x0F then 0x00 exactly 24 bytes later: ~1/65536 per byte.
  EXPECT_LE(d.frames(), 10);
  // The decoder recovers right after: a real frame is decoded.
  const SbusBytes b = encode_sbus_frame(numbered(7));
  d.push(b.data(), b.size());
  d.push(b.data(), b.size());
  EXPECT_EQ(d.last_frame(), numbered(7));
}
