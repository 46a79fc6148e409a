#pragma once
// The motors' thrust curve on the flight's output stage: the allocator solves
// in thrust (its linear model f_i = mu_a t_i n_i is exact in thrust units, t_i
// in [0, 1] a fraction of mu_a), and each motor's thrust T_i = mu_a t_i is sent
// as the throttle that gives it on the measured curve. PX4 linearises its
// motors with one factor (THR_MDL_FAC, T ~ (1 - k) u + k u^2); this uses the
// thrust stand's fitted curve itself (the airframe file's motor.model, the
// same motor file the simulator's motors follow).
//
// The curve (N, throttle u in [0, 1], supply voltage V in volts):
//   T(u, V) = T_ref(u s(V)),   s(V) = (V / V_ref)^a,
// T_ref the thrust at reference throttle x on the stand at V_ref (the motor
// file's table, its end tangents outside it, never below 0), a the file's
// voltage exponent (1 unless fitted). T_ref is tabulated at construction on
// kSamples evenly spaced x in [0, x_max], x_max = s(kMaxVoltageRatio V_ref),
// with T_ref(0) = 0 (throttle 0 stops the motor), and is linear between
// samples; it must not decrease (a flat start is the motor's dead band).
//
// The inverse u(T, V) (throttle()) is exact on that curve: T(u(T, V), V) = T
// for 0 < T < T(1, V). Edges: T <= 0 or NaN -> 0 (motor stopped);
// T >= T(1, V) -> 1. It is monotone in T (non-decreasing; a jump from 0 to the
// end of the dead band just above T = 0), a binary search over the table and
// one division: no allocation, bounded time. Throttles are always within [0, 1].
//
// Voltage: the measured battery voltage (telemetry); a reading outside
// [kMinVoltageRatio, kMaxVoltageRatio] x V_ref or not finite (no telemetry
// yet, a failed read) is replaced by fallback_V (the stand's V_ref unless set).
#include <array>
#include <functional>
#include <string>

namespace momav::flight {

class ThrustCurveMap {
 public:
  static constexpr int kSamples = 1025;
  static constexpr double kMinVoltageRatio = 0.5, kMaxVoltageRatio = 1.5;

  // `thrust_at_reference_N(x)`: T_ref at reference throttle x >= 0 (called
  // kSamples times here, never later). Throws InputError naming `name`
  // unless reference_V > 0, 0 < voltage_exponent <= 3, and the samples are
  // finite, non-decreasing and positive somewhere below x = 1.
  ThrustCurveMap(const std::function<double(double)>& thrust_at_reference_N, double reference_V,
                 double voltage_exponent, std::string name);

  const std::string& name() const { return name_; }
  double reference_V() const { return ref_V_; }
  double voltage_exponent() const { return a_; }
  double fallback_V() const { return fallback_V_; }
  void set_fallback_V(double v);  // InputError unless within the plausible range
  // The measured voltage if plausible (header comment), else fallback_V().
  double supply_V(double measured_V) const;

  double thrust_N(double throttle, double supply_V) const;    // T(u, V); u clamped to [0, 1], NaN -> 0
  double throttle(double thrust_N, double supply_V) const;    // u(T, V), in [0, 1]
  double max_thrust_N(double supply_V) const { return thrust_N(1.0, supply_V); }  // T(1, V)
  // The lowest throttle that gives thrust (the end of the dead band) at V.
  double spin_throttle(double supply_V) const;

 private:
  double scale(double supply_V) const;  // s(V) of the plausible voltage
  double ref_thrust(double x) const;    // T_ref(x), linear between samples
  std::array<double, kSamples> T_{};    // T_ref at x_k = k dx
  double dx_ = 0, ref_V_ = 0, a_ = 1, fallback_V_ = 0;
  int first_positive_ = 0;              // first k with T_k > 0
  std::string name_;
};

}  // namespace momav::flight
