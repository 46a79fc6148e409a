// The flight loop's radio-operated arming and set-points (FlightLoop with an
// OperatorLogic, flight/operator/operator_logic.hpp): kept apart from flight_loop.cpp.
#include <cstdio>

#include "flight/flight_loop.hpp"
#include "flight/operator/operator_logic.hpp"

namespace momav::flight {

Setpoint FlightLoop::operator_setpoint() const { return op_->setpoint(); }

void FlightLoop::operator_tick(double now, double dt, bool fresh) {
  ArmingChecks c;
  c.fault_latched = arming_.fault() != Fault::None;
  c.pose_fresh = fresh;
  c.battery_V = hw_.motor.voltage_V;
  c.min_battery_V = o_.min_battery_V;
  if (!arming_.armed()) {
    const Setpoint pv = op_->preview_setpoint();
    const PoseTarget t{pv.position_m, pv.orientation, pv.velocity_m_s, pv.angular_velocity_rad_s,
                       pv.acceleration_m_s2, pv.angular_acceleration_rad_s2};
    pid_.preview(pose_sample_.position_m, pose_sample_.orientation, t, c.force_N, c.torque_Nm);
  }
  const OperatorStep st =
      op_->step(now, dt, c, arming_.armed(), pose_sample_.position_m, pid_.velocity_estimate(), log_);
  if (st.cut) {
    char d[160];
    std::snprintf(d, sizeof d, "%s", st.why);
    latch(Fault::RadioLinkLost, now, d);
  }
  if (st.arm && arming_.state() == ArmState::Disarmed && !done_ && arming_.request_arm(fresh)) arm_now(now);
  if (st.disarm && arming_.armed()) {
    arming_.request_disarm();
    log_.event(now, st.why);
  }
  if (st.end_flight) done_ = true;
}

}  // namespace momav::flight
