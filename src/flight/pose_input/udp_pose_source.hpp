#pragma once
// A small documented UDP datagram for pose sources other than OptiTrack
// (docs/flight.md), 44 bytes, little-endian:
//   char[4]  magic "MPOS"
//   uint32   sequence number
//   float64  sender timestamp, s (logged only)
//   float32  x, y, z            position, m, world frame (z up)
//   float32  qw, qx, qy, qz     orientation body -> world (normalised on receipt)
// Anything else (wrong size, magic, non-finite numbers) is counted and ignored.
#include <array>
#include <cstdint>
#include <string>

#include "flight/pose_input/pose_source.hpp"
#include "flight/pose_input/udp_socket.hpp"

namespace momav::flight {

constexpr int kPoseDatagramBytes = 44;
using PoseDatagram = std::array<std::uint8_t, kPoseDatagramBytes>;
PoseDatagram encode_pose_datagram(const PoseSample& s, double timestamp_s);
// False when the bytes are not a valid datagram.
bool decode_pose_datagram(const std::uint8_t* data, int n, PoseSample& out);

class UdpPoseSource final : public PoseSource {
 public:
  UdpPoseSource(const std::string& bind_ip, int port);
  bool poll(PoseSample& out) override;
  const char* name() const override { return "udp"; }
  int port() const { return rx_.port(); }
  long bad_packets() const { return bad_; }

 private:
  UdpReceiver rx_;
  std::array<std::uint8_t, 512> buf_{};
  long bad_ = 0;
};

}  // namespace momav::flight
