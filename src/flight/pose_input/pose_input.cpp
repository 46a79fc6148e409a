#include "flight/pose_input/pose_input.hpp"

#include "flight/pose_input/udp_pose_source.hpp"
#include "io/errors.hpp"

namespace momav::flight {

PoseInputKind parse_pose_input_kind(const std::string& name, const std::string& option) {
  if (name == "natnet") return PoseInputKind::NatNet;
  if (name == "udp") return PoseInputKind::Udp;
  throw InputError("", option, "expected natnet or udp, got '" + name + "'");
}

std::unique_ptr<PoseSource> make_pose_source(const PoseInputOptions& o) {
  if (o.kind == PoseInputKind::NatNet) return std::make_unique<NatNetPoseSource>(o.natnet);
  return std::make_unique<UdpPoseSource>(o.udp_bind_ip, o.udp_port);
}

}  // namespace momav::flight
