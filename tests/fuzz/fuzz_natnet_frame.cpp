// NatNet frame-of-data packets (flight/pose_input/natnet_frame.hpp). The first byte picks
// the NatNet version (3.0, 4.0, 4.1), the rest is the packet. A frame that
// parses is re-encoded and must parse again to the same rigid bodies.
// fuzz-sources: flight/pose_input/natnet_frame.cpp flight/pose_input/natnet_pose_source.cpp flight/pose_input/udp_socket.cpp
#include <cstring>

#include "flight/pose_input/natnet_frame.hpp"
#include "flight/pose_input/natnet_pose_source.hpp"
#include "fuzz_support.hpp"

namespace nn = momav::flight::natnet;

namespace {
template <class T>
bool same(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }  // NaN payloads too
bool same_body(const nn::RigidBody& a, const nn::RigidBody& b) {
  return a.id == b.id && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z) && same(a.qx, b.qx) &&
         same(a.qy, b.qy) && same(a.qz, b.qz) && same(a.qw, b.qw) && same(a.mean_error, b.mean_error) &&
         a.tracking_valid == b.tracking_valid;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > std::size_t(nn::kMaxPacket) + 1) return 0;
  static const nn::Version versions[3] = {{3, 0}, {4, 0}, {4, 1}};
  const nn::Version v = versions[data[0] % 3];
  static nn::Frame f, g;
  f = nn::Frame{};
  if (nn::parse_frame(data + 1, int(size - 1), v, f) != nullptr) return 0;
  MOMAV_FUZZ_CHECK(f.rigid_body_count >= 0 && f.rigid_body_count <= nn::kMaxRigidBodies);
  for (int i = 0; i < f.rigid_body_count; ++i) momav::flight::natnet_to_pose(f.rigid_bodies[i], data[0] & 0x80, 1);
  static std::uint8_t buf[nn::kMaxPacket];
  const int n = nn::encode_frame(f, v, buf, nn::kMaxPacket);
  MOMAV_FUZZ_CHECK(n > 0);
  g = nn::Frame{};
  MOMAV_FUZZ_CHECK(nn::parse_frame(buf, n, v, g) == nullptr);
  MOMAV_FUZZ_CHECK(g.frame_number == f.frame_number && g.rigid_body_count == f.rigid_body_count);
  for (int i = 0; i < f.rigid_body_count; ++i) MOMAV_FUZZ_CHECK(same_body(f.rigid_bodies[i], g.rigid_bodies[i]));
  MOMAV_FUZZ_CHECK(same(g.timestamp_s, f.timestamp_s) && g.transmit_ticks == f.transmit_ticks);
  return 0;
}
