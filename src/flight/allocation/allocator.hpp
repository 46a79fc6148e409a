#pragma once
// The flight allocator interface: turns a desired world-frame force and torque
// into motor throttles u_i in [0, 1] and arm angles a_i (rad) for an airframe
// whose arms all rotate (paper Section IV). Implementations:
//   * SqpAllocator  (flight/allocation/sqp_allocator.hpp): the paper's SQP (Alg. 1);
//   * PinvAllocator (flight/allocation/pinv_allocator.hpp): least norm on the (c_i, s_i)
//     space, the SQP's initializer and fallback.
// Plain C++ API, no CLI needed. allocate() does no heap allocation; an
// allocator keeps a pointer to the Airframe, which must outlive it.
//
// Typical loop (250 Hz..1 kHz):
//   auto alloc = make_allocator(AllocatorKind::Sqp, airframe, settings);
//   ...
//   const AllocatorOutput& out = alloc->allocate({q, F_world, M_world, dt});
//   if (out.fault) cut_motors();  else send(out.throttle, out.arm_angle_rad);
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "core/actuator_failures.hpp"
#include "core/airframe.hpp"
#include "core/wrench_map.hpp"
#include "flight/allocation/allocator_settings.hpp"

namespace momav::flight {

struct AllocatorInput {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world (q)
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();          // F
  Eigen::Vector3d torque_world_Nm = Eigen::Vector3d::Zero();        // M (about the body origin)
  double dt_s = 0.004;  // measured period of the control loop (arm velocity = da / dt)
};

enum class AllocatorStatus {
  Converged,  // the allocator's own solution (SQP converged / pseudoinverse)
  Fallback,   // SQP failed this tick; the output is the pseudoinverse solution
  Fault,      // max_fail consecutive failures: all throttles are zero (latched until reset())
};
const char* to_string(AllocatorStatus s);

struct AllocatorOutput {
  core::ArmVector throttle;       // u_i, always within [0, 1] (clamped on output)
  core::ArmVector arm_angle_rad;  // a_i, continuous over revolutions (not wrapped)
  AllocatorStatus status = AllocatorStatus::Converged;
  bool fault = false;        // == (status == Fault)
  int iterations = 0;        // SQP iterations of this solve (0 for the pseudoinverse)
  bool hit_max_iter = false; // this solve ran out of iterations (a fallback unless status == Converged)
  double residual = 0;       // ||G||: wrench error of the output (N and Nm stacked), body frame
  double objective = 0;      // O of the output (0 for the pseudoinverse)
  int consecutive_failures = 0;
  bool wrench_limited = false;  // the set-point was brought back inside what the motors produce (flight/allocation/wrench_limiter.hpp)
};

// Counters since construction / reset(), for benches and logs.
struct AllocatorStats {
  long solves = 0;
  long fallbacks = 0;       // failed SQP solves answered by the pseudoinverse
  long max_iter_hits = 0;   // solves that ran out of iterations
  long early_exits = 0;     // ... of which answered by their own (feasible, improved) iterate (guarded SQP)
  long nonfinite = 0;       // solves that produced NaN/inf
  long faults = 0;          // times max_fail was reached
  long limited = 0;         // set-points brought back inside what the motors produce
};

class Allocator {
 public:
  virtual ~Allocator() = default;
  // One solve, warm-started from the previous output. The returned reference
  // stays valid until the next call. Never allocates, never throws.
  virtual const AllocatorOutput& allocate(const AllocatorInput& in) = 0;
  // Forget the previous solution (the next solve starts from the pseudoinverse
  // with no arm-velocity history), clear the fault latch and the counters.
  virtual void reset() = 0;
  // As reset(), but with the arms' present angles as history (a_prev), e.g.
  // the measured angles at arming; the pseudoinverse angles are unwrapped
  // against them.
  virtual void reset(const core::ArmVector& arm_angle_rad) = 0;
  virtual const AllocatorOutput& last() const = 0;
  // Failed actuators (core/actuator_failures.hpp, e.g. from
  // flight/failure_detector.hpp): from the next solve on, a failed motor's
  // throttle is held at 0 and a jammed arm at its jam angle, its motor a
  // push-only fixed-tilt thruster. No re-initialisation: the next solve
  // continues from the previous output (with the failed motor's throttle
  // zeroed and the jammed arm at its jam angle). Kept across reset().
  // Does not allocate.
  virtual void set_failures(const core::ActuatorFailures& failures) = 0;
  virtual const core::ActuatorFailures& failures() const = 0;
  virtual const AllocatorStats& stats() const = 0;
  virtual bool fault() const { return last().fault; }
  virtual const char* name() const = 0;  // "sqp", "sqp-paper" or "pinv"
};

enum class AllocatorKind { Sqp, Pinv };
// "sqp" or "pinv" (throws InputError(\"\", option, ...) otherwise).
AllocatorKind parse_allocator_kind(const std::string& name, const std::string& option = "--allocator");

// Builds an allocator for `airframe` (every arm rotating, with motor thrust and
// torque constants and spin directions; throws InputError otherwise). The SQP
// variant comes from settings.variant.
std::unique_ptr<Allocator> make_allocator(AllocatorKind kind, const core::Airframe& airframe,
                                          const AllocatorSettings& settings);

// Desired wrench in the body frame (G's q^-1 F, q^-1 M).
inline core::Wrench body_wrench(const AllocatorInput& in) {
  const Eigen::Matrix3d Rt = in.orientation.toRotationMatrix().transpose();
  core::Wrench w;
  w << Rt * in.force_world_N, Rt * in.torque_world_Nm;
  return w;
}

}  // namespace momav::flight
