#pragma once
// One propulsion unit for the simulator: throttle u in [0, 1] -> thrust and
// drag torque. Linear in the throttle with the airframe's constants
// (mu = 13 N, tau = 0.18 Nm on MOMAV), optionally with a first-order spin-up
// lag. Current and rpm are only for the simulated telemetry: current from
// power ~ thrust^1.5 scaled to the thrust stand's 22.8 A at 80 % throttle,
// rpm ~ sqrt(thrust). docs/flight.md.
// With a fitted motor model from the sizing work (sizing/motor_model.hpp,
// configs/motors/*.yaml) thrust T(u) and current I(T) come from its curves
// (extrapolated along the end tangent outside the stand's range), the drag
// torque stays proportional to thrust (tau / mu per newton), and the thrust
// follows the supply voltage the motor sees (set_supply_V, the battery's
// terminal voltage): T(u, V) = T_model(u (V / V_model)^a), V_model the voltage
// the model was taken at, a its thrust exponent (sizing/motor_model.hpp).
namespace momav::sizing {
class MotorModel;
}

namespace momav::plant {

struct MotorParams {
  double thrust_constant_N = 13.0;
  double torque_constant_Nm = 0.18;
  double time_constant_s = 0.02;   // spin-up lag (assumed; 0 = instantaneous)
  double current_at_full_A = 31.9; // 22.8 A at u = 0.8: 22.8 / 0.8^1.5
  double rpm_at_full = 17000;
  const sizing::MotorModel* fitted = nullptr;  // optional; must outlive the motor
};

class SimulatedMotor {
 public:
  explicit SimulatedMotor(MotorParams p = {}) : p_(p) {}
  void step(double throttle, double dt_s);
  void reset(double throttle = 0) { u_eff_ = throttle; }
  // The voltage at the motor's ESC (fitted model only; until set: the model's own voltage).
  void set_supply_V(double volts);
  // Fault injection: the motor stops (the propeller spins down with the
  // lag as if commanded 0, whatever the throttle); `momav fly --inject motor-out`.
  void fail() { failed_ = true; }
  bool failed() const { return failed_; }
  double thrust_N() const;
  double torque_Nm() const;  // magnitude, along s_i n_i
  double current_A() const;
  double rpm() const;
  double effective_throttle() const { return u_eff_; }
  const MotorParams& params() const { return p_; }

 private:
  MotorParams p_;
  double u_eff_ = 0;
  double supply_scale_ = 1;  // (V / V_model)^a
  bool failed_ = false;
};

}  // namespace momav::plant
