#include "flight/pose_input/pose_gate.hpp"

#include <cmath>

namespace momav::flight {

const char* to_string(PoseRejection r) {
  switch (r) {
    case PoseRejection::None: return "none";
    case PoseRejection::NonFinite: return "non_finite";
    case PoseRejection::OutsideVolume: return "outside_volume";
    case PoseRejection::NotAdvancing: return "not_advancing";
    case PoseRejection::Jump: return "jump";
  }
  return "unknown";
}

PoseRejection PoseGate::check(const PoseSample& s, double now) {
  auto reject = [&](PoseRejection r, long& count) {
    ++count;
    last_ = r;
    return r;
  };
  const Eigen::Vector4d q = s.orientation.coeffs();
  if (!s.position_m.allFinite() || !q.allFinite() || !std::isfinite(s.time_s) || q.norm() < 0.5 || q.norm() > 2.0)
    return reject(PoseRejection::NonFinite, n_.non_finite);
  for (int k = 0; k < 3; ++k)
    if (!(s.position_m[k] >= o_.volume_min_m[k] && s.position_m[k] <= o_.volume_max_m[k]))
      return reject(PoseRejection::OutsideVolume, n_.outside_volume);
  // Frame times (the source's clock) where the source has them, else the loop's arrival times.
  const bool timed = s.time_s > 0 && last_ok_.time_s > 0;
  if (have_) {
    const bool advances = timed ? s.time_s > last_ok_.time_s
                                : (s.sequence == 0 || last_ok_.sequence == 0 || s.sequence > last_ok_.sequence);
    if (!advances) return reject(PoseRejection::NotAdvancing, n_.not_advancing);
    const double dt = timed ? s.time_s - last_ok_.time_s : std::max(0.0, now - last_ok_arrival_);
    const double dp = (s.position_m - last_ok_.position_m).norm();
    const double da = s.orientation.normalized().angularDistance(last_ok_.orientation.normalized());
    if (dp > o_.max_speed_m_s * dt + o_.jump_margin_m || da > o_.max_rate_rad_s * dt + o_.jump_margin_rad)
      return reject(PoseRejection::Jump, n_.jump);
  }
  have_ = true;
  last_ok_ = s;
  last_ok_arrival_ = now;
  last_ = PoseRejection::None;
  return PoseRejection::None;
}

}  // namespace momav::flight
