#include "flight/pose_input/natnet_pose_source.hpp"

#include <cstdio>

#include "io/errors.hpp"

namespace momav::flight {

NatNetPoseSource::NatNetPoseSource(const NatNetOptions& o)
    : o_(o), rx_("natnet", o.bind_ip, o.port, o.multicast_group, o.interface_ip) {}

PoseSample natnet_to_pose(const natnet::RigidBody& b, bool y_up, std::uint64_t seq) {
  PoseSample s;
  s.sequence = seq;
  const Eigen::Vector3d p(b.x, b.y, b.z);
  const Eigen::Quaterniond q = Eigen::Quaterniond(b.qw, b.qx, b.qy, b.qz).normalized();
  if (!y_up) {
    s.position_m = p;
    s.orientation = q;
  } else {
    // Motive Y-up (x, y, z) -> world Z-up (x, -z, y): a +90 degree rotation about x.
    const Eigen::Quaterniond c(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    s.position_m = c * p;
    s.orientation = c * q * c.conjugate();
  }
  return s;
}

int natnet_packet_pose(const std::uint8_t* data, int n, const NatNetOptions& o, natnet::Frame& frame, PoseSample& out,
                       const char** error) {
  if (n >= 2 && (data[0] | data[1] << 8) != natnet::kFrameOfData) return 0;  // other message types
  if (const char* err = natnet::parse_frame(data, n, o.version, frame)) {
    if (error) *error = err;
    return -1;
  }
  int got = 0;
  for (int i = 0; i < frame.rigid_body_count; ++i) {
    const natnet::RigidBody& b = frame.rigid_bodies[i];
    if (b.id != o.rigid_body_id || !b.tracking_valid) continue;
    out = natnet_to_pose(b, o.y_up, std::uint64_t(frame.frame_number));
    out.time_s = frame.timestamp_s;
    got = 1;
  }
  return got;
}

bool NatNetPoseSource::poll(PoseSample& out) {
  bool got = false;
  for (;;) {
    const int n = rx_.receive(buf_.data(), int(buf_.size()));
    if (n < 0) break;
    const int r = natnet_packet_pose(buf_.data(), n, o_, frame_, out, &last_error_);
    if (r < 0) ++bad_;
    if (r > 0) got = true;
  }
  return got;
}

natnet::Version parse_natnet_version(const std::string& text, const std::string& option) {
  int major = 0, minor = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d.%d%c", &major, &minor, &extra) != 2 || major < 3 || major > 4 || minor < 0)
    throw InputError("", option, "expected a NatNet version 3.x or 4.x such as 4.1, got '" + text + "'");
  return {major, minor};
}

}  // namespace momav::flight
