#include "flight/flight_outcome.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/airframe_file.hpp"
#include "flight/flight_log.hpp"
#include "flight/flight_loop.hpp"
#include "flight/operator/operator_logic.hpp"

namespace momav::flight {

std::optional<double> descent_speed_before(const std::vector<FlightLogRow>& rows, std::size_t k, double window_s) {
  if (k >= rows.size()) return std::nullopt;
  // New pose samples only: a row repeats the last pose until the next frame arrives.
  double n = 0, st = 0, sz = 0, stt = 0, stz = 0;
  const double t0 = rows[k].t_s;
  for (std::size_t i = k + 1; i-- > 0;) {
    const FlightLogRow& x = rows[i];
    if (t0 - x.t_s > window_s + 1e-9) break;
    if (i > 0 && x.position_m[0] == rows[i - 1].position_m[0] && x.position_m[1] == rows[i - 1].position_m[1] &&
        x.position_m[2] == rows[i - 1].position_m[2])
      continue;
    const double t = x.t_s - t0, z = x.position_m[2];
    n += 1, st += t, sz += z, stt += t * t, stz += t * z;
  }
  const double den = n * stt - st * st;
  if (n < 3 || !(den > 0)) {  // too few frames in the window: the difference over it
    std::size_t j = k;
    while (j > 0 && t0 - rows[j - 1].t_s <= window_s + 1e-9) --j;
    const double dt = t0 - rows[j].t_s;
    if (!(dt > 0)) return std::nullopt;
    return std::abs(rows[k].position_m[2] - rows[j].position_m[2]) / dt;
  }
  return std::abs((n * stz - st * sz) / den);
}

namespace {
FlightOutcome observe(const FlightLog& log, const FlightLoop& loop, const OperatorLogic* op) {
  FlightOutcome r;
  if (op) {
    for (int k = 0; k < op->rejections(); ++k) {
      const ArmingRejectionRecord& x = op->rejection(k);
      r.arming_rejections.push_back({x.t_s, to_string(x.reason), x.detail.data()});
    }
    r.link_losses = op->link_losses();
    if (op->failsafe()) r.failsafe = op->failsafe();
  }
  if (!r.failsafe && loop.fault() != Fault::None) r.failsafe = to_string(loop.fault());
  if (!r.failsafe && loop.failsafe()) r.failsafe = loop.failsafe();  // a failsafe that landed (stale_pose)
  r.wrench_rejections = loop.wrench_rejections();
  r.completed = loop.completed();
  r.interrupted = loop.signals() > 0 || loop.fault() == Fault::Signal;
  r.failure_landing = loop.failure_landing();
  const PoseRejectionCounts& pr = loop.pose_rejections();
  r.pose_rejected[0] = pr.non_finite;
  r.pose_rejected[1] = pr.outside_volume;
  r.pose_rejected[2] = pr.not_advancing;
  r.pose_rejected[3] = pr.jump;
  if (loop.first_armed_time_s() >= 0) r.armed_at_s = loop.first_armed_time_s();
  if (const BlindReturn& b = loop.blind_return(); b.seen) {
    r.blind_s = b.blind_s;
    r.blind_position_error_m = b.position_error_m;
    r.blind_orientation_error_deg = b.orientation_error_deg;
  }
  const auto& rows = log.rows();
  if (rows.empty()) return r;
  r.max_height_m = rows.front().position_m[2];
  for (const auto& x : rows) r.max_height_m = std::max(r.max_height_m, double(x.position_m[2]));
  if (!r.armed_at_s) return r;
  double z_arm = 0;
  std::size_t k = 0;
  while (k < rows.size() && rows[k].t_s < *r.armed_at_s - 1e-9) ++k;
  if (k >= rows.size()) return r;
  z_arm = rows[k].position_m[2];
  for (; k < rows.size(); ++k)
    if (rows[k].position_m[2] > z_arm + 0.05) {
      r.takeoff_at_s = rows[k].t_s;
      break;
    }
  if (!r.takeoff_at_s) return r;
  for (; k < rows.size(); ++k)
    if (rows[k].position_m[2] < z_arm + 0.02) {
      r.touchdown_speed_m_s = descent_speed_before(rows, k);
      break;
    }
  const auto& last = rows.back();
  r.landed = r.touchdown_speed_m_s.has_value() && last.position_m[2] < z_arm + 0.05 &&
             last.state != std::uint8_t(ArmState::Armed);
  return r;
}

}  // namespace

FlightOutcome flight_outcome(const FlightLog& log, const FlightLoop& loop, const OperatorLogic* op,
                             const OutcomeThresholds& t) {
  FlightOutcome r = observe(log, loop, op);
  r.impact_speed_m_s = r.touchdown_speed_m_s;
  classify_outcome(r, log, t);
  return r;
}

OutcomeThresholds outcome_thresholds(const core::AirframeFile& file) {
  OutcomeThresholds t;
  t.ground = core::ground_geometry(file);
  for (const core::Arm& a : file.airframe.arms) t.motors_m.push_back(a.position_m);
  return t;
}

namespace {
// The ground rule of classify_outcome for one row: "tipped", "sunk" or nullptr.
const char* down_off_legs(const FlightLogRow& x, double z_arm, const OutcomeThresholds& t) {
  const core::GroundGeometry& g = *t.ground;
  const Eigen::Vector3d p(x.position_m[0], x.position_m[1], x.position_m[2]);
  const Eigen::Quaterniond q(x.orientation_wxyz[0], x.orientation_wxyz[1], x.orientation_wxyz[2],
                             x.orientation_wxyz[3]);
  if (!(q.norm() > 0.5)) return nullptr;
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double rest_z = z_arm, ground = z_arm - core::leg_rest_depth_m(g);
  if (p.z() < rest_z - t.sunk_m) return "sunk";
  // The lowest point of the frame: legs, hull, motors, and each propeller as a ball of its radius
  // about its motor (the flight does not model the disc's plane: the farthest it can reach).
  double low = std::numeric_limits<double>::infinity();
  for (const auto& r : g.legs_m) low = std::min(low, (R * r).z());
  for (const auto& r : g.hull_m) low = std::min(low, (R * r).z());
  for (const auto& r : t.motors_m) low = std::min(low, (R * r).z() - g.propeller_radius_m);
  const bool near_ground = p.z() + low < ground + t.ground_tolerance_m;
  if (near_ground && !core::stands_on_legs(g, R.transpose() * Eigen::Vector3d::UnitZ())) return "tipped";
  return nullptr;
}
}  // namespace

void classify_outcome(FlightOutcome& r, const FlightLog& log, const OutcomeThresholds& t) {
  const auto& rows = log.rows();
  const auto armed = std::uint8_t(ArmState::Armed);
  r.max_position_error_m = 0;
  r.max_orientation_error_deg = 0;
  r.cut_height_m.reset();
  r.down_off_legs_at_s.reset();
  r.down_off_legs.clear();
  bool lost = false;
  double bad_since = -1, z_arm = 0, off_since = -1;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const FlightLogRow& x = rows[k];
    const bool is_armed = x.state == armed;
    if (is_armed && (k == 0 || rows[k - 1].state != armed)) z_arm = x.position_m[2];
    // The motors stopped: the first row after an armed one that is not armed, or the end while armed.
    if (is_armed && (k + 1 == rows.size() || rows[k + 1].state != armed))
      r.cut_height_m = std::max(0.0, double(x.position_m[2]) - z_arm);
    if (!is_armed) {
      bad_since = off_since = -1;
      continue;
    }
    // Down on something other than the legs (measured poses only: the open-loop descent logs its
    // prediction with both error columns 0).
    const bool predicted = x.position_error_mm == 0.0f && x.orientation_error_deg == 0.0f;
    const char* off = t.ground && !predicted ? down_off_legs(x, z_arm, t) : nullptr;
    if (!off) {
      off_since = -1;
    } else {
      if (off_since < 0) off_since = x.t_s;
      if (x.t_s - off_since >= t.ground_hold_s - 1e-9 && !r.down_off_legs_at_s) {
        r.down_off_legs_at_s = off_since;
        r.down_off_legs = off;
      }
    }
    const double pe = 1e-3 * x.position_error_mm, oe = x.orientation_error_deg;
    r.max_position_error_m = std::max(r.max_position_error_m, pe);
    r.max_orientation_error_deg = std::max(r.max_orientation_error_deg, oe);
    const bool bad = !(pe <= t.position_error_m) || !(oe <= t.orientation_error_deg);
    if (!bad) {
      bad_since = -1;
    } else {
      if (bad_since < 0) bad_since = x.t_s;
      if (x.t_s - bad_since > t.error_hold_s) lost = true;
    }
  }
  if (r.blind_s) {
    r.max_position_error_m = std::max(r.max_position_error_m, *r.blind_position_error_m);
    r.max_orientation_error_deg = std::max(r.max_orientation_error_deg, *r.blind_orientation_error_deg);
    // Beyond the bounds on return: for how long? Unseen. An open-loop drift from a constant force or
    // torque error grows with the square of the time, e(t) = E (t / T)^2 over the blind time T, so it
    // was beyond a bound b for T (1 - sqrt(b / E)) of it.
    const double ratio = std::max(*r.blind_position_error_m / t.position_error_m,
                                  *r.blind_orientation_error_deg / t.orientation_error_deg);
    if (!std::isfinite(ratio) || (ratio > 1.0 && *r.blind_s * (1.0 - 1.0 / std::sqrt(ratio)) > t.error_hold_s))
      lost = true;
  }
  const bool hard_impact = r.impact_speed_m_s && *r.impact_speed_m_s > t.touchdown_speed_m_s;
  const bool cut_high = r.cut_height_m && *r.cut_height_m > t.cut_height_m;
  if (hard_impact || cut_high || r.down_off_legs_at_s)
    r.outcome = "crashed";
  else if (lost)
    r.outcome = "lost_control";
  else if (r.interrupted)
    r.outcome = "aborted";
  else if (r.failsafe || r.failure_landing)
    r.outcome = "failsafe_landed";
  else if (r.completed)
    r.outcome = "completed";
  else
    r.outcome = "landed";
}

int outcome_exit_status(const std::string& o) {
  if (o == "completed" || o == "landed") return 0;
  if (o == "crashed" || o == "lost_control") return 4;
  if (o == "aborted") return 130;
  return 3;
}

}  // namespace momav::flight
