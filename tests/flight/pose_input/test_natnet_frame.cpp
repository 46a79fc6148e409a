// NatNet frame-of-data packets (versions 3 and 4): byte layout, round trips,
// truncated/corrupt packets, and a loopback sender feeding the pose source.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "flight/pose_input/natnet_frame.hpp"
#include "flight/pose_input/natnet_pose_source.hpp"
#include "flight/pose_input/udp_socket.hpp"
#include "io/errors.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::flight::natnet;

namespace {
Frame one_body_frame() {
  Frame f;
  f.frame_number = 4242;
  f.marker_sets = 0;
  f.labeled_markers = 0;
  f.rigid_body_count = 1;
  f.rigid_bodies[0] = {7, 1.0f, 2.0f, 3.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0005f, true};
  f.timestamp_s = 12.5;
  return f;
}
std::int32_t i32_at(const std::vector<std::uint8_t>& b, int off) {
  std::int32_t v;
  std::memcpy(&v, &b[off], 4);
  return v;
}
float f32_at(const std::vector<std::uint8_t>& b, int off) {
  float v;
  std::memcpy(&v, &b[off], 4);
  return v;
}
std::vector<std::uint8_t> encode(const Frame& f, Version v) {
  std::vector<std::uint8_t> b(kMaxPacket);
  const int n = encode_frame(f, v, b.data(), int(b.size()));
  EXPECT_GT(n, 0);
  b.resize(std::size_t(std::max(n, 0)));
  return b;
}
}  // namespace

TEST(NatNetFrame, Version3LayoutByteByByte) {
  const auto b = encode(one_body_frame(), {3, 0});
  // header 4 + frame 4 + 4 counts before the body (sets, other, bodies) ...
  // payload: frame, nsets, nother, nrb, body(38), nskel, nlabeled, nforce, ndevices,
  // timecode(8), timestamp(8), 3 high-res stamps(24), params(2), eod(4) = 116 bytes
  ASSERT_EQ(b.size(), 120u);
  EXPECT_EQ(b[0], 7);
  EXPECT_EQ(b[1], 0);
  EXPECT_EQ(b[2] | (b[3] << 8), 116);
  EXPECT_EQ(i32_at(b, 4), 4242);
  EXPECT_EQ(i32_at(b, 8), 0);   // marker sets
  EXPECT_EQ(i32_at(b, 12), 0);  // other markers
  EXPECT_EQ(i32_at(b, 16), 1);  // rigid bodies
  EXPECT_EQ(i32_at(b, 20), 7);  // id
  EXPECT_FLOAT_EQ(f32_at(b, 24), 1.0f);
  EXPECT_FLOAT_EQ(f32_at(b, 48), 1.0f);  // qw
  EXPECT_EQ(b[56] & 1, 1);               // tracking valid
}

TEST(NatNetFrame, Version41AddsSectionSizesAndAssets) {
  const auto b = encode(one_body_frame(), {4, 1});
  // 7 sections get a 4-byte size after their count, plus the assets section (count + size).
  ASSERT_EQ(b.size(), 120u + 7 * 4 + 8);
  EXPECT_EQ(i32_at(b, 8), 0);    // marker sets
  EXPECT_EQ(i32_at(b, 12), 0);   // its size
  EXPECT_EQ(i32_at(b, 24), 1);   // rigid bodies
  EXPECT_EQ(i32_at(b, 28), 38);  // their size in bytes
  EXPECT_EQ(i32_at(b, 32), 7);   // id
  // 4.0 has the 3.x layout.
  EXPECT_EQ(encode(one_body_frame(), {4, 0}).size(), 120u);
}

TEST(NatNetFrame, RoundTripsForEachVersionWithMarkersAndSeveralBodies) {
  for (Version v : {Version{3, 0}, Version{3, 1}, Version{4, 0}, Version{4, 1}, Version{4, 2}}) {
    Frame f = one_body_frame();
    f.marker_sets = 2;
    f.markers_per_set = 5;
    f.labeled_markers = 7;
    f.rigid_body_count = 3;
    for (int i = 0; i < 3; ++i) f.rigid_bodies[i] = {i + 1, 0.1f * i, -0.2f, 1.5f, 0.1f, 0.2f, 0.3f, 0.927362f, 0.f, i != 1};
    f.mid_exposure_ticks = 111;
    f.transmit_ticks = 333;
    const auto b = encode(f, v);
    Frame g;
    ASSERT_EQ(parse_frame(b.data(), int(b.size()), v, g), nullptr) << v.major << "." << v.minor;
    EXPECT_EQ(g.frame_number, 4242);
    ASSERT_EQ(g.rigid_body_count, 3);
    EXPECT_EQ(g.rigid_bodies[2].id, 3);
    EXPECT_FLOAT_EQ(g.rigid_bodies[2].x, 0.2f);
    EXPECT_FLOAT_EQ(g.rigid_bodies[2].qw, 0.927362f);
    EXPECT_FALSE(g.rigid_bodies[1].tracking_valid);
    EXPECT_DOUBLE_EQ(g.timestamp_s, 12.5);
    EXPECT_EQ(g.mid_exposure_ticks, 111u);
    EXPECT_EQ(g.transmit_ticks, 333u);
  }
}

TEST(NatNetFrame, TruncatedAndCorruptPacketsAreRejectedNotCrashing) {
  Frame f = one_body_frame();
  f.marker_sets = 1;
  f.labeled_markers = 3;
  const auto b = encode(f, {4, 1});
  Frame g;
  for (std::size_t n = 0; n < b.size(); ++n) {
    std::vector<std::uint8_t> cut(b.begin(), b.begin() + long(n));
    // Keep the header's byte count consistent with the cut so the inner checks are exercised too.
    if (n >= 4) {
      const std::uint16_t nb = std::uint16_t(n - 4);
      std::memcpy(&cut[2], &nb, 2);
    }
    EXPECT_NE(parse_frame(cut.data(), int(n), {4, 1}, g), nullptr) << n;
  }
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3000; ++trial) {
    auto c = b;
    for (int k = 0; k < 4; ++k) c[4 + rng() % (c.size() - 4)] = std::uint8_t(rng());
    parse_frame(c.data(), int(c.size()), {4, 1}, g);  // must not crash or read out of bounds
  }
  auto wrong = b;
  wrong[0] = 5;
  EXPECT_STREQ(parse_frame(wrong.data(), int(wrong.size()), {4, 1}, g), "not a frame of data");
}

TEST(NatNetPoseSource, LoopbackSenderDeliversTheConfiguredRigidBody) {
  for (Version v : {Version{3, 1}, Version{4, 1}}) {
    NatNetOptions o;
    o.bind_ip = "127.0.0.1";
    o.port = 0;
    o.multicast_group = "";
    o.version = v;
    o.rigid_body_id = 2;
    NatNetPoseSource src(o);
    UdpSender tx("127.0.0.1", src.port());
    PoseSample s;
    EXPECT_FALSE(src.poll(s));
    Frame f = one_body_frame();
    f.rigid_body_count = 2;
    f.rigid_bodies[0] = {1, 9.f, 9.f, 9.f, 0.f, 0.f, 0.f, 1.f, 0.f, true};
    const double h = std::sqrt(0.5);
    f.rigid_bodies[1] = {2, 0.5f, -0.25f, 1.25f, 0.f, 0.f, float(h), float(h), 0.f, true};  // yaw 90 deg
    std::vector<std::uint8_t> b(kMaxPacket);
    const int n = encode_frame(f, v, b.data(), int(b.size()));
    ASSERT_TRUE(tx.send(b.data(), n));
    bool got = false;
    for (int k = 0; k < 200 && !got; ++k) {
      got = src.poll(s);
      if (!got) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(got);
    EXPECT_EQ(s.sequence, 4242u);
    EXPECT_NEAR(s.position_m.x(), 0.5, 1e-6);
    EXPECT_NEAR(s.position_m.z(), 1.25, 1e-6);
    EXPECT_NEAR((s.orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-6);
    // A frame where the body is not tracked is no pose update.
    f.rigid_bodies[1].tracking_valid = false;
    tx.send(b.data(), encode_frame(f, v, b.data(), int(b.size())));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_FALSE(src.poll(s));
  }
}

TEST(NatNetPoseSource, YUpStreamsAreConvertedToZUp) {
  RigidBody b{1, 1.f, 2.f, 3.f, 0.f, 0.f, 0.f, 1.f, 0.f, true};
  // Motive Y up: its y is the height, its z points towards -y of a Z-up frame.
  PoseSample s = natnet_to_pose(b, true, 1);
  EXPECT_NEAR((s.position_m - Eigen::Vector3d(1, -3, 2)).norm(), 0, 1e-6);
  // A yaw (rotation about Motive's vertical y) becomes a rotation about z.
  const double h = std::sqrt(0.5);
  b.qy = float(h);
  b.qw = float(h);
  s = natnet_to_pose(b, true, 1);
  const Eigen::Vector3d axis = Eigen::AngleAxisd(s.orientation).axis();
  EXPECT_NEAR(std::abs(axis.z()), 1.0, 1e-6);
}

TEST(NatNetPoseSource, VersionParsing) {
  EXPECT_EQ(parse_natnet_version("3.1", "--v").major, 3);
  EXPECT_EQ(parse_natnet_version("4.1", "--v").minor, 1);
  EXPECT_THROW(parse_natnet_version("2.10", "--v"), momav::InputError);
  EXPECT_THROW(parse_natnet_version("four", "--v"), momav::InputError);
}
