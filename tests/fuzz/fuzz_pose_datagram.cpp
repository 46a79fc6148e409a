// The 44-byte UDP pose datagram (flight/pose_input/udp_pose_source.hpp). Accepted poses
// are finite with a unit quaternion, and survive an encode/decode round trip.
// fuzz-sources: flight/pose_input/udp_pose_source.cpp flight/pose_input/udp_socket.cpp
#include <cmath>

#include "flight/pose_input/udp_pose_source.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  momav::flight::PoseSample s;
  if (!momav::flight::decode_pose_datagram(data, int(size), s)) return 0;
  MOMAV_FUZZ_CHECK(s.position_m.allFinite() && s.orientation.coeffs().allFinite());
  MOMAV_FUZZ_CHECK(std::abs(s.orientation.norm() - 1.0) < 1e-9);
  const momav::flight::PoseDatagram d = momav::flight::encode_pose_datagram(s, 0.0);
  momav::flight::PoseSample r;
  MOMAV_FUZZ_CHECK(momav::flight::decode_pose_datagram(d.data(), int(d.size()), r));
  MOMAV_FUZZ_CHECK(r.sequence == s.sequence);
  MOMAV_FUZZ_CHECK((r.position_m - s.position_m).norm() <= 1e-6 * (1.0 + s.position_m.norm()));
  return 0;
}
