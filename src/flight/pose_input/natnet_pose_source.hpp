#pragma once
// Pose from OptiTrack Motive's NatNet data stream (UDP, multicast or
// unicast; default data port 1511, multicast group 239.255.42.99): the frame's
// rigid body with the configured id. Frames without it, or where it is not
// tracked, do not count as a pose update (so the stale-pose failsafe sees them).
#include <array>
#include <memory>
#include <string>

#include "flight/pose_input/natnet_frame.hpp"
#include "flight/pose_input/pose_source.hpp"
#include "flight/pose_input/udp_socket.hpp"

namespace momav::flight {

struct NatNetOptions {
  std::string bind_ip = "0.0.0.0";
  int port = 1511;
  std::string multicast_group = "239.255.42.99";  // "" for unicast
  std::string interface_ip = "0.0.0.0";
  natnet::Version version{4, 1};
  int rigid_body_id = 1;
  bool y_up = false;  // Motive's default streams Y up; set when it is not switched to Z up
};

class NatNetPoseSource final : public PoseSource {
 public:
  explicit NatNetPoseSource(const NatNetOptions& o);
  bool poll(PoseSample& out) override;
  const char* name() const override { return "natnet"; }
  int port() const { return rx_.port(); }
  long bad_packets() const { return bad_; }
  const char* last_error() const { return last_error_; }

 private:
  NatNetOptions o_;
  UdpReceiver rx_;
  std::array<std::uint8_t, natnet::kMaxPacket + 1> buf_{};
  natnet::Frame frame_{};
  long bad_ = 0;
  const char* last_error_ = "";
};

// "3.0", "4.0", "4.1" ... -> Version (InputError naming `option` otherwise).
natnet::Version parse_natnet_version(const std::string& text, const std::string& option);
// One received datagram, as NatNetPoseSource handles it (also used by the
// simulator's motion capture, simulation/sim_mocap_pose_source.hpp, so both go
// through the same pipeline): returns 1 and fills `out` when it is a frame of
// data holding the rigid body `o.rigid_body_id` with tracking valid; 0 when
// it is another message or the body is absent or not tracked (not a new
// measurement); -1 when the frame is malformed (*error set).
int natnet_packet_pose(const std::uint8_t* data, int len, const NatNetOptions& o, natnet::Frame& scratch,
                       PoseSample& out, const char** error);
// Converts a NatNet rigid body to the z-up world frame.
PoseSample natnet_to_pose(const natnet::RigidBody& b, bool y_up, std::uint64_t sequence);

}  // namespace momav::flight
