#pragma once
// The failure model shared by the fault analysis (analysis/fault_analysis.hpp)
// and the flight module (flight/failure_detector.hpp, the allocators): which
// motors are out and which arms are jammed at which angle, and the airframe
// those failures leave.
//  * motor out: the arm gives no force and no torque, so its columns leave
//    the wrench map (and the allocator holds its throttle at 0);
//  * arm jam: the arm stops turning at an angle; its motor still works, so
//    the arm becomes a fixed-tilt thruster along n_i(angle) that only pushes
//    (a propeller does not reverse).
// Fixed-size, no heap: the flight loop keeps one of these.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/airframe.hpp"
#include "core/hover_problem.hpp"

namespace momav::core {

enum class FailureKind { MotorOut, ArmJam };
// "motor" / "arm_jam" (the JSON spelling of `momav faults`).
const char* to_string(FailureKind k);

struct ActuatorFailures {
  std::uint32_t motor_out = 0;   // bit i: arm i's motor gives no thrust
  std::uint32_t arm_jammed = 0;  // bit i: arm i is frozen at jam_angle_rad[i] (its motor works)
  std::array<double, kMaxArms> jam_angle_rad{};

  bool any() const { return (motor_out | arm_jammed) != 0; }
  bool motor_failed(int arm) const { return (motor_out >> arm) & 1u; }
  bool jammed(int arm) const { return (arm_jammed >> arm) & 1u; }
  void fail_motor(int arm) { motor_out |= 1u << arm; }
  void jam_arm(int arm, double angle_rad) {
    arm_jammed |= 1u << arm;
    jam_angle_rad[std::size_t(arm)] = angle_rad;
  }
  // Number of failed actuators (a jammed arm whose motor is also out counts once).
  int count() const;
  bool operator==(const ActuatorFailures& o) const;
};

// The airframe the failures leave: arms whose motor is out are removed,
// jammed rotating arms become fixed-tilt arms along their jammed thrust
// direction (jamming a fixed-tilt arm changes nothing). `push_only` has a bit
// per remaining arm that may only push (the jammed ones); `original_arm[k]`
// is the intact airframe's index of remaining arm k.
struct DegradedAirframe {
  Airframe airframe;
  std::vector<int> original_arm;
  std::uint32_t push_only = 0;
  int rank = 0;  // actuation_rank(airframe): 6 = still fully actuated
  bool fully_actuated() const { return rank == 6; }
};
// Throws std::invalid_argument for an arm index outside the airframe.
DegradedAirframe apply_failures(const Airframe& intact, const ActuatorFailures& failures);
// The same into `out`, without heap allocation once `out` holds a copy of
// `intact` (out.airframe = intact; out.original_arm with capacity for its
// arms): the flight module re-derives the degraded airframe in the tick a
// failure is detected (flight/setpoint_relaxation.hpp).
void apply_failures(const Airframe& intact, const ActuatorFailures& failures, DegradedAirframe& out);

// Hover limits of the degraded airframe (units of the weight), from the
// intact airframe's per-arm limits `intact_max_thrust` (empty = none): the
// remaining arms keep their limits, jammed arms push only.
HoverLimits degraded_limits(const DegradedAirframe& d, const HoverLimits& intact);

// Every set of `k` failed motors (k = 1, 2) of an n-arm airframe, in
// lexicographic order of the arm indices.
std::vector<ActuatorFailures> motor_failure_sets(int arms, int k);

}  // namespace momav::core
