#pragma once
// The rotating arm's actuator (modified KST MS325 servo with its PID loop),
// as seen from the set-point: a pure time delay, then proportional tracking
// with velocity saturation,
//   da/dt = clamp(K (s(t - T) - a), -v_max, v_max).
// It reaches a set-point without overshoot (paper Fig. 5A). The default
// values are the fit to ../shared/reference/arm-actuator/steps-and-chirps.csv
// (plant/arm_actuator_fit.hpp; docs/flight.md gives the fit error).
// Fixed-size delay line: no allocation while stepping.
#include <array>

namespace momav::plant {

struct ArmActuatorParams {
  double delay_s = 0.0181;        // T (fit); T + 1/K = 31.7 ms ~ the paper's 36 ms phase lag
  double gain_1_s = 73.5;         // K (fit)
  double max_speed_rad_s = 14.56; // v_max (fit): 2.32 rev/s (paper: ~2.4 rev/s)
};

class ArmActuator {
 public:
  static constexpr int kMaxDelaySteps = 512;
  // step_s: the integration step the actuator will be stepped with.
  ArmActuator(ArmActuatorParams p = {}, double step_s = 0.001, double initial_angle_rad = 0.0);
  // Advance one step with the controller's present set-point.
  void step(double setpoint_rad);
  // Set angle and the delay line to `a` (at rest).
  void reset(double angle_rad);
  // Fault injection: the arm stops where it is and no longer follows its
  // set-point (`momav fly --inject arm-jam`).
  void jam() { jammed_ = true; velocity_ = 0; }
  bool jammed() const { return jammed_; }
  double angle() const { return angle_; }
  double velocity() const { return velocity_; }
  // The PID output the firmware would report: velocity / v_max in [-1, 1].
  double duty() const { return velocity_ / p_.max_speed_rad_s; }
  const ArmActuatorParams& params() const { return p_; }

 private:
  ArmActuatorParams p_;
  double dt_;
  int delay_steps_;
  std::array<double, kMaxDelaySteps> line_{};
  int head_ = 0;
  double angle_ = 0, velocity_ = 0;
  bool jammed_ = false;
};

}  // namespace momav::plant
