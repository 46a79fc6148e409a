#pragma once
// The operator's side of a flight: the transmitter (a RadioSource into a
// RemoteInput), arming by switch (operator_arming.hpp), set-points from the
// sticks and trajectory switches (operator_navigator.hpp) and the reaction
// to a lost radio link:
//   land (default): x, y, yaw held, roll and pitch to level, then descend at
//     land_rate_m_s: level first (flight/level_first_landing.hpp: the height held,
//     or climbed to the turn clearance, until the set-point is level and the
//     measured tilt is within the tolerance); touchdown (the set-point touchdown_gap_m below the drone
//     while |vz| < touchdown_speed_m_s for touchdown_hold_s) disarms and ends
//     the flight. Latched: the link coming back does not resume the flight
//     (the arm switch down still disarms at once).
//   cut: the flight loop latches the radio_link_lost fault (throttle 0 on
//     the wire in the same tick) - the old software's only reaction.
// The flight loop calls step() once per tick. No allocation.
#include <array>

#include "flight/flight_log.hpp"
#include "flight/level_first_landing.hpp"
#include "flight/operator/operator_arming.hpp"
#include "flight/operator/operator_navigator.hpp"
#include "flight/operator/remote_input.hpp"

namespace momav::flight {

struct ArmingRejectionRecord {
  double t_s = 0;
  ArmingRejection reason = ArmingRejection::None;
  std::array<char, 160> detail{};
};

struct OperatorStep {
  bool arm = false, disarm = false, cut = false, end_flight = false;
  const char* why = "";  // for disarm / cut: the log line
};

class OperatorLogic {
 public:
  static constexpr int kMaxRejections = 64;
  OperatorLogic(const RemoteConfig& c, RadioSource& radio, const LevelFirstConfig& level_first = {});

  // The set-point the drone would get if it armed now (for the wrench check).
  Setpoint preview_setpoint() const { return nav_.target_setpoint(in_); }
  // One tick. `checks` comes filled with what the flight loop knows (fault,
  // pose freshness, battery, wrench preview); the remote's part is added here.
  // orientation: the measured one (the link-loss landing descends once level).
  OperatorStep step(double now_s, double dt_s, ArmingChecks checks, bool armed, const Eigen::Vector3d& position_m,
                    const Eigen::Vector3d& velocity_m_s, FlightLog& log,
                    const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
  const Setpoint& setpoint() const { return nav_.setpoint(); }

  const RemoteInput& input() const { return in_; }
  const ArmingGate& gate() const { return gate_; }
  const StickNavigator& navigator() const { return nav_; }
  int rejections() const { return n_rej_; }
  const ArmingRejectionRecord& rejection(int k) const { return rej_[k]; }
  int link_losses() const { return link_losses_; }
  bool landing() const { return landing_; }
  // "link_loss_land", "link_loss_cut", or nullptr when no link-loss failsafe ran.
  const char* failsafe() const { return failsafe_; }

 private:
  const RemoteConfig& c_;
  RadioSource& radio_;
  RemoteInput in_;
  ArmingGate gate_;
  StickNavigator nav_;
  std::array<ArmingRejectionRecord, kMaxRejections> rej_{};
  int n_rej_ = 0;
  int link_losses_ = 0;
  bool link_prev_ = false, landing_ = false, said_switch_up_ = false;
  double touchdown_since_ = -1, rest_z_ = 0;
  LevelFirstLanding level_;
  bool level_started_ = false;
  const char* failsafe_ = nullptr;
};

}  // namespace momav::flight
