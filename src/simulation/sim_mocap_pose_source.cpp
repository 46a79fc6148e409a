// Simulated motion capture through the NatNet pipeline (simulation/sim_mocap_pose_source.hpp).
#include "simulation/sim_mocap_pose_source.hpp"

#include <algorithm>
#include <limits>

namespace momav::simulation {
using namespace momav::flight;

void fill_natnet_frame(const plant::MocapFrame& f, natnet::Frame& frame) {
  natnet::RigidBody& b = frame.rigid_bodies[0];
  b.x = float(f.position_m.x());
  b.y = float(f.position_m.y());
  b.z = float(f.position_m.z());
  b.qw = float(f.orientation.w());
  b.qx = float(f.orientation.x());
  b.qy = float(f.orientation.y());
  b.qz = float(f.orientation.z());
  b.tracking_valid = f.tracking_valid;
  frame.frame_number = std::int32_t(f.frame_number);
  frame.timestamp_s = f.exposure_s;
}

SimMocapPoseSource::SimMocapPoseSource(const plant::MomavPlant& plant, const plant::MocapOptions& o)
    : plant_(plant), model_(o) {
  natnet_.version = natnet::Version{4, 1};
  natnet_.rigid_body_id = 1;
  natnet_.y_up = false;  // Motive streams Z up (operator-interface.md)
  frame_.rigid_body_count = 1;
  frame_.rigid_bodies[0].id = natnet_.rigid_body_id;
}

bool SimMocapPoseSource::add_fault(const Injection& f) {
  if (!is_pose_fault(f.kind) || n_faults_ == kMaxFaults) return false;
  faults_[std::size_t(n_faults_++)] = ScheduledFault{f};
  return true;
}

bool SimMocapPoseSource::poll(PoseSample& out) {
  const double now = plant_.time_s();
  const Eigen::Vector3d p = plant_.state().position_m;
  const Eigen::Quaterniond q = plant_.state().orientation;
  if (!have_prev_) {
    t_prev_ = now;
    p_prev_ = p;
    q_prev_ = q;
    have_prev_ = true;
  }
  // Exposures up to now: the true pose interpolated between the last two polls.
  while (model_.next_exposure_s() <= now) {
    const double span = now - t_prev_;
    const double s = span > 0 ? std::clamp((model_.next_exposure_s() - t_prev_) / span, 0.0, 1.0) : 1.0;
    const plant::MocapFrame f = model_.capture(p_prev_ + s * (p - p_prev_), q_prev_.slerp(s, q));
    ++captured_;
    if (f.dropped) {
      ++dropped_;
      continue;
    }
    if (count_ == kQueue) {  // more frames in flight than fit: the oldest is lost
      head_ = (head_ + 1) % kQueue;
      --count_;
      ++dropped_;
    }
    queue_[(head_ + count_) % kQueue] = f;
    ++count_;
  }
  t_prev_ = now;
  p_prev_ = p;
  q_prev_ = q;

  // Deliver what has arrived, as NatNet datagrams.
  bool got = false;
  while (count_ > 0 && queue_[head_].arrival_s <= now + 1e-12) {
    const plant::MocapFrame& f = queue_[head_];
    head_ = (head_ + 1) % kQueue;
    --count_;
    if (frozen) continue;
    fill_natnet_frame(f, frame_);
    natnet::RigidBody& b = frame_.rigid_bodies[0];  // the fault injections below change it
    bool withheld = false, changed = false;
    for (int k = 0; k < n_faults_; ++k) {
      ScheduledFault& sf = faults_[std::size_t(k)];
      const Injection& inj = sf.f;
      if (now + 1e-12 < inj.at_s) continue;
      switch (inj.kind) {
        case InjectionKind::PoseLoss:
          if (inj.active(now)) withheld = true;
          break;
        case InjectionKind::PoseFreeze:
          if (!inj.active(now)) break;
          if (!sf.have_frozen) {
            sf.have_frozen = true;
            sf.frozen_timestamp_s = have_last_ ? last_timestamp_s_ : frame_.timestamp_s;
            sf.frozen_frame_number = have_last_ ? last_frame_number_ : frame_.frame_number;
          }
          frame_.timestamp_s = sf.frozen_timestamp_s;
          frame_.frame_number = sf.frozen_frame_number;
          changed = true;
          break;
        case InjectionKind::PoseNan:
          if (sf.done || !f.tracking_valid) break;
          sf.done = changed = true;
          if (inj.nan_quaternion) b.qw = std::numeric_limits<float>::quiet_NaN();
          else b.z = std::numeric_limits<float>::quiet_NaN();
          break;
        case InjectionKind::PoseJump:
          if (sf.done || !f.tracking_valid) break;
          sf.done = changed = true;
          b.x += float(inj.offset_m.x());
          b.y += float(inj.offset_m.y());
          b.z += float(inj.offset_m.z());
          break;
        default: break;
      }
    }
    if (withheld || changed) ++faulted_;
    if (withheld) continue;
    last_timestamp_s_ = frame_.timestamp_s;
    last_frame_number_ = frame_.frame_number;
    have_last_ = true;
    const int n = natnet::encode_frame(frame_, natnet_.version, packet_.data(), int(packet_.size()));
    if (n <= 0) continue;
    PoseSample s;
    const int r = natnet_packet_pose(packet_.data(), n, natnet_, scratch_, s, nullptr);
    if (r > 0) {
      out = s;
      got = true;
      ++delivered_;
    } else if (!f.tracking_valid) {
      ++untracked_;
    }
  }
  return got;
}

}  // namespace momav::simulation
