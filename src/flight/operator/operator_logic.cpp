#include "flight/operator/operator_logic.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

namespace momav::flight {

OperatorLogic::OperatorLogic(const RemoteConfig& c, RadioSource& radio, const LevelFirstConfig& lf)
    : c_(c), radio_(radio), in_(c), nav_(c), level_(lf) {}

OperatorStep OperatorLogic::step(double now, double dt, ArmingChecks ck, bool armed, const Eigen::Vector3d& pos,
                                 const Eigen::Vector3d& vel, FlightLog& log, const Eigen::Quaterniond& measured) {
  OperatorStep out;
  char line[FlightLog::kEventChars];
  radio_.poll(now, in_);
  if (!armed && gate_.state() == ArmingGate::State::Armed) gate_.disarmed_externally();

  const bool link = in_.link_ok(now);
  if (link_prev_ && !link) {
    ++link_losses_;
    const char* cause = in_.receiver_failsafe()    ? "receiver failsafe flag"
                        : in_.link_quality_zero() ? "receiver reports link quality 0"
                                                  : "no valid frame within the time-out";
    if (armed && c_.link_loss == LinkLossReaction::Cut) {
      failsafe_ = "link_loss_cut";
      std::snprintf(line, sizeof line, "radio link lost (%s); reaction cut", cause);
      out.cut = true;
      out.why = "radio link lost; reaction cut";
      log.event(now, line);
    } else if (armed) {
      failsafe_ = "link_loss_land";
      landing_ = true;
      nav_.begin_landing();
      std::snprintf(line, sizeof line, "radio link lost (%s); reaction land (x, y, yaw held; level first, then down at %.2f m/s)",
                    cause, c_.land_rate_m_s);
      log.event(now, line);
    } else {
      log.event(now, "radio link lost (disarmed)");
    }
  } else if (!link_prev_ && link) {
    log.event(now, in_.frames() > 0 && link_losses_ > 0 ? "radio link back" : "radio link up");
  }
  link_prev_ = link;

  const bool switch_up = in_.function(kRcArm) > c_.switch_threshold;
  if (landing_) {
    if (!armed) {
      out.end_flight = true;
      return out;
    }
    if (link && !switch_up) {  // the operator's switch always disarms
      out.disarm = true;
      out.end_flight = true;
      out.why = "disarmed by the arm switch during the link-loss landing";
      return out;
    }
    // Level first: the navigator holds the height until its roll and pitch are 0 and the drone is
    // within the tolerance of level.
    const double tilt = tilt_between_rad(measured, nearest_level(measured));
    if (!level_started_) {
      level_.begin(nav_.setpoint().position_m.z(), rest_z_, tilt);
      level_started_ = true;
    }
    const LevelFirstLanding::Phase phase = level_.phase();
    const bool down = level_.step(nav_.setpoint().position_m.z(), nav_.level(), tilt);
    if (level_.phase() != phase) {
      if (down)
        std::snprintf(line, sizeof line, "landing: level (tilt %.1f deg), descending from %.2f m", tilt * 180.0 / M_PI,
                      nav_.setpoint().position_m.z());
      else
        std::snprintf(line, sizeof line, "landing: tilt %.1f deg, holding %.2f m to level again", tilt * 180.0 / M_PI,
                      level_.hold_z_m());
      log.event(now, line);
    }
    nav_.set_landing_hold(down ? std::nullopt : std::optional<double>(level_.hold_z_m()));
    nav_.update(dt, in_);
    const bool still = std::abs(vel.z()) < c_.touchdown_speed_m_s;
    const bool gap = pos.z() - nav_.setpoint().position_m.z() >= c_.touchdown_gap_m;
    if (down && still && gap) {
      if (touchdown_since_ < 0) touchdown_since_ = now;
      if (now - touchdown_since_ >= c_.touchdown_hold_s - 1e-9) {
        out.disarm = true;
        out.end_flight = true;
        out.why = "touchdown: disarmed (link-loss landing)";
      }
    } else {
      touchdown_since_ = -1;
    }
    return out;
  }
  if (!link) return out;  // switch and sticks unknown: nothing changes (armed: cut above)

  ck.link_ok = true;
  ck.x = in_.function(kRcX);
  ck.y = in_.function(kRcY);
  ck.z = in_.function(kRcZ);
  ck.yaw = in_.function(kRcYaw);
  ck.pitch = in_.function(kRcPitch);
  ck.roll = in_.function(kRcRoll);
  ck.centre_min = c_.centre_min;
  ck.centre_max = c_.centre_max;
  ck.z_max = c_.z_max;
  ck.max_force_xy_N = c_.arm_max_force_xy_N;
  ck.max_force_up_N = c_.arm_max_force_up_N;
  ck.max_torque_Nm = c_.arm_max_torque_Nm;
  if (gate_.state() == ArmingGate::State::WaitSwitchDown && switch_up && !said_switch_up_) {
    log.event(now, "arm switch is up: move it down before arming");
    said_switch_up_ = true;
  }
  switch (gate_.update(switch_up, ck)) {
    case ArmingGate::Action::Arm:
      out.arm = true;
      rest_z_ = pos.z();
      nav_.reset(in_);
      break;
    case ArmingGate::Action::Disarm:
      out.disarm = true;
      out.why = "disarmed by the arm switch";
      break;
    case ArmingGate::Action::Reject: {
      if (n_rej_ < kMaxRejections) {
        ArmingRejectionRecord& r = rej_[std::size_t(n_rej_++)];
        r.t_s = now;
        r.reason = gate_.rejection();
        std::snprintf(r.detail.data(), r.detail.size(), "%s", gate_.detail());
      }
      std::snprintf(line, sizeof line, "arming rejected: %s: %s",
                    to_string(gate_.rejection()), gate_.detail());
      log.event(now, line);
      break;
    }
    case ArmingGate::Action::None: break;
  }
  if (armed || out.arm) nav_.update(out.arm ? 0.0 : dt, in_);
  return out;
}

}  // namespace momav::flight
