#pragma once
// Which pose source flies the real drone: OptiTrack's NatNet stream
// (natnet_pose_source.hpp) or the simple pose datagram (udp_pose_source.hpp).
#include <memory>
#include <string>

#include "flight/pose_input/natnet_pose_source.hpp"
#include "flight/pose_input/pose_source.hpp"

namespace momav::flight {

enum class PoseInputKind { NatNet, Udp };
// "natnet" | "udp" (InputError naming `option` otherwise).
PoseInputKind parse_pose_input_kind(const std::string& name, const std::string& option);

struct PoseInputOptions {
  PoseInputKind kind = PoseInputKind::NatNet;
  NatNetOptions natnet;
  std::string udp_bind_ip = "0.0.0.0";
  int udp_port = 5005;
};

std::unique_ptr<PoseSource> make_pose_source(const PoseInputOptions& o);

}  // namespace momav::flight
