#include "flight/natnet_pose_source.hpp"

#include <cstdio>

#include "io/errors.hpp"

namespace momav {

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

bool NatNetPoseSource::poll(PoseSample& out) {
  bool got = false;
  for (;;) {
    const int n = rx_.receive(buf_.data(), int(buf_.size()));
    if (n < 0) break;
    if (n >= 2 && (buf_[0] | buf_[1] << 8) != natnet::kFrameOfData) continue;  // other message types
    if (const char* err = natnet::parse_frame(buf_.data(), n, o_.version, frame_)) {
      ++bad_;
      last_error_ = err;
      continue;
    }
    for (int i = 0; i < frame_.rigid_body_count; ++i) {
      const natnet::RigidBody& b = frame_.rigid_bodies[i];
      if (b.id != o_.rigid_body_id || !b.tracking_valid) continue;
      out = natnet_to_pose(b, o_.y_up, std::uint64_t(frame_.frame_number));
      got = true;
    }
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

}  // namespace momav
