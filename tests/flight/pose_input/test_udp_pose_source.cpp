#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <thread>

#include "flight/pose_input/udp_pose_source.hpp"

using namespace momav;
using namespace momav::flight;

TEST(PoseDatagram, DocumentedLayout) {
  PoseSample s;
  s.sequence = 0x01020304;
  s.position_m = {0.5, -1.0, 2.0};
  s.orientation = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
  const PoseDatagram d = encode_pose_datagram(s, 1.0);
  EXPECT_EQ(std::memcmp(d.data(), "MPOS", 4), 0);
  EXPECT_EQ(d[4], 0x04);  // little-endian sequence
  EXPECT_EQ(d[7], 0x01);
  // float64 1.0 = 0x3FF0000000000000 at offset 8
  EXPECT_EQ(d[15], 0x3F);
  EXPECT_EQ(d[14], 0xF0);
  // float32 0.5 = 0x3F000000 at offset 16 (x), -1.0 = 0xBF800000 at 20
  EXPECT_EQ(d[19], 0x3F);
  EXPECT_EQ(d[23], 0xBF);
  EXPECT_EQ(d[22], 0x80);
  PoseSample back;
  ASSERT_TRUE(decode_pose_datagram(d.data(), int(d.size()), back));
  EXPECT_EQ(back.sequence, 0x01020304u);
  EXPECT_NEAR((back.position_m - s.position_m).norm(), 0, 1e-7);
  EXPECT_NEAR(back.orientation.angularDistance(s.orientation), 0, 1e-6);
}

TEST(PoseDatagram, RejectsWrongSizeMagicAndNonFinite) {
  PoseSample s;
  PoseDatagram d = encode_pose_datagram(s, 0);
  PoseSample out;
  EXPECT_FALSE(decode_pose_datagram(d.data(), 43, out));
  PoseDatagram bad = d;
  bad[0] = 'X';
  EXPECT_FALSE(decode_pose_datagram(bad.data(), 44, out));
  bad = d;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bad[16], &nan, 4);
  EXPECT_FALSE(decode_pose_datagram(bad.data(), 44, out));
  bad = d;
  const float zero = 0;
  std::memcpy(&bad[28], &zero, 4);  // qw = 0 with qx = qy = qz = 0: not a rotation
  EXPECT_FALSE(decode_pose_datagram(bad.data(), 44, out));
}

TEST(UdpPoseSource, LoopbackDeliversTheNewestPose) {
  UdpPoseSource src("127.0.0.1", 0);
  UdpSender tx("127.0.0.1", src.port());
  for (int k = 1; k <= 3; ++k) {
    PoseSample s;
    s.sequence = std::uint64_t(k);
    s.position_m = {double(k), 0, 0};
    const auto d = encode_pose_datagram(s, 0);
    tx.send(d.data(), int(d.size()));
  }
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  tx.send(junk, 5);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  PoseSample got;
  ASSERT_TRUE(src.poll(got));
  EXPECT_EQ(got.sequence, 3u);
  EXPECT_EQ(src.bad_packets(), 1);
  EXPECT_FALSE(src.poll(got));
}
