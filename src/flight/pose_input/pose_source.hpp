#pragma once
// Where the flight loop gets the drone's pose: motion capture (NatNet, or the
// simple UDP datagram of udp_pose_source.hpp) on the real drone, the model in
// simulation. poll() never blocks and never allocates.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace momav::flight {

struct PoseSample {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();          // world, z up
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  std::uint64_t sequence = 0;  // frame number from the source
  double time_s = 0;           // the source's frame time (s; its own clock, e.g. Motive's), 0 = unknown
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  // Returns true and fills `out` when a new pose arrived since the last call
  // (the newest one when several did).
  virtual bool poll(PoseSample& out) = 0;
  virtual const char* name() const = 0;
};

}  // namespace momav::flight
