#include "flight/flight_outcome.hpp"

#include <algorithm>
#include <cmath>

#include "flight/flight_log.hpp"
#include "flight/flight_loop.hpp"
#include "flight/operator/operator_logic.hpp"

namespace momav::flight {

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
      const std::size_t j = k >= 3 ? k - 3 : 0;
      const double dt = rows[k].t_s - rows[j].t_s;
      if (dt > 0) r.touchdown_speed_m_s = std::abs(rows[k].position_m[2] - rows[j].position_m[2]) / dt;
      break;
    }
  const auto& last = rows.back();
  r.landed = r.touchdown_speed_m_s.has_value() && last.position_m[2] < z_arm + 0.05 &&
             last.state != std::uint8_t(ArmState::Armed);
  return r;
}

}  // namespace

FlightOutcome flight_outcome(const FlightLog& log, const FlightLoop& loop, const OperatorLogic* op) {
  FlightOutcome r = observe(log, loop, op);
  r.impact_speed_m_s = r.touchdown_speed_m_s;
  classify_outcome(r, log);
  return r;
}

void classify_outcome(FlightOutcome& r, const FlightLog& log, const OutcomeThresholds& t) {
  const auto& rows = log.rows();
  const auto armed = std::uint8_t(ArmState::Armed);
  r.max_position_error_m = 0;
  r.max_orientation_error_deg = 0;
  r.cut_height_m.reset();
  bool lost = false;
  double bad_since = -1, z_arm = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const FlightLogRow& x = rows[k];
    const bool is_armed = x.state == armed;
    if (is_armed && (k == 0 || rows[k - 1].state != armed)) z_arm = x.position_m[2];
    // The motors stopped: the first row after an armed one that is not armed, or the end while armed.
    if (is_armed && (k + 1 == rows.size() || rows[k + 1].state != armed))
      r.cut_height_m = std::max(0.0, double(x.position_m[2]) - z_arm);
    if (!is_armed) {
      bad_since = -1;
      continue;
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
  const bool hard_impact = r.impact_speed_m_s && *r.impact_speed_m_s > t.touchdown_speed_m_s;
  const bool cut_high = r.cut_height_m && *r.cut_height_m > t.cut_height_m;
  if (hard_impact || cut_high)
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
