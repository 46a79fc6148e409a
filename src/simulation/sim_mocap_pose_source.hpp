#pragma once
// The simulator's motion capture as the flight loop sees it: the true pose
// of the simulated drone, measured by sim/mocap_model.hpp at its own frame
// clock, encoded as NatNet frame-of-data packets and handed to the flight
// loop through natnet_packet_pose(), the same parser and conversion as the
// real drone's NatNetPoseSource. Frames arrive when their latency (and
// jitter) has passed; a dropped frame never arrives; an occluded one arrives
// with tracking-valid false and is not a pose update. No allocation after
// construction.
//
// Pose faults (simulation/fault_injection.hpp) enter in those frames, before
// they are encoded: one frame with a NaN position or quaternion, one frame
// off by a jump, frames that keep their timestamp and frame number (a
// stalled Motive clock, the pose itself still current), no frames at all.
#include <array>

#include "flight/pose_input/natnet_pose_source.hpp"
#include "flight/pose_input/pose_source.hpp"
#include "plant/mocap_model.hpp"
#include "plant/momav_plant.hpp"
#include "simulation/fault_injection.hpp"

namespace momav::simulation {

// The first rigid body, frame number and exposure time of a NatNet frame from
// one simulated motion-capture frame (as Motive sends it; used here and by the world).
void fill_natnet_frame(const plant::MocapFrame& f, flight::natnet::Frame& frame);

class SimMocapPoseSource final : public flight::PoseSource {
 public:
  static constexpr int kQueue = 2048;  // frames in flight (1 s of latency at 2 kHz)
  SimMocapPoseSource(const plant::MomavPlant& plant, const plant::MocapOptions& o);
  // Now = the plant's clock.
  bool poll(flight::PoseSample& out) override;
  const char* name() const override { return "sim-natnet"; }
  bool frozen = false;  // the stream stops (no frame arrives): tests of the stale-pose failsafe
  static constexpr int kMaxFaults = 16;
  // A pose-nan, pose-jump, pose-freeze or pose-loss injection; false for another kind or when kMaxFaults are given.
  bool add_fault(const Injection& f);
  long frames_faulted() const { return faulted_; }  // frames changed or withheld by a pose fault

  const plant::MocapModel& model() const { return model_; }
  long frames_captured() const { return captured_; }
  long frames_dropped() const { return dropped_; }
  long frames_untracked() const { return untracked_; }
  long frames_delivered() const { return delivered_; }

 private:
  const plant::MomavPlant& plant_;
  plant::MocapModel model_;
  flight::NatNetOptions natnet_;
  std::array<plant::MocapFrame, kQueue> queue_{};
  int head_ = 0, count_ = 0;
  bool have_prev_ = false;
  double t_prev_ = 0;
  Eigen::Vector3d p_prev_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_prev_ = Eigen::Quaterniond::Identity();
  std::array<std::uint8_t, 4096> packet_{};
  flight::natnet::Frame frame_{}, scratch_{};
  long captured_ = 0, dropped_ = 0, untracked_ = 0, delivered_ = 0, faulted_ = 0;
  struct ScheduledFault {
    Injection f;
    bool done = false;  // one-frame faults: applied
    bool have_frozen = false;
    double frozen_timestamp_s = 0;
    std::int32_t frozen_frame_number = 0;
  };
  std::array<ScheduledFault, kMaxFaults> faults_{};
  int n_faults_ = 0;
  double last_timestamp_s_ = 0;
  std::int32_t last_frame_number_ = 0;
  bool have_last_ = false;
};

}  // namespace momav::simulation
