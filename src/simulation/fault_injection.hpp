#pragma once
// Faults injected into a simulated flight at given simulated times
// (`momav fly --sim --inject KIND@T_S`, repeatable). Each enters where the real
// one does, so the flight software meets it unchanged:
//   motor-out:ARM, arm-jam:ARM     the simulated motor stops / arm freezes (plant/momav_plant.hpp);
//                                  the flight software notices it from the telemetry
//   pose-nan[:position|:quaternion] one motion-capture frame with a NaN position (or quaternion)
//   pose-jump:DX,DY,DZ             one frame's position off by (DX, DY, DZ) m
//   pose-freeze:S                  for S s frames keep coming with the same timestamp and frame number
//   pose-loss:S                    no frame for S s
//                                  (pose faults: in the NatNet frames of sim_mocap_pose_source.hpp)
//   setpoint-step:DX,DY,DZ         the reference jumps by (DX, DY, DZ) m and stays there
//   radio-loss:S                   the transmitter link is gone for S s: the receiver's bytes say so
//   radio-channel:CH=V:S           channel CH (0..15) reads V (normalised, 0..1) for S s
//                                  (radio faults: in the receiver bytes of sim_receiver.hpp)
//   i2c-error:ADDR:N               the next N transfers to I2C address ADDR fail (faulty_i2c_bus.hpp)
//   signal:NAME                    SIGINT, SIGTERM, SIGHUP or SIGPIPE arrives (INT, TERM, HUP, PIPE)
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/actuator_failures.hpp"

namespace momav::plant {
class MomavPlant;
}

namespace momav::simulation {

// An actuator failure injected into the plant.
struct InjectedFailure {
  core::FailureKind kind = core::FailureKind::MotorOut;
  int arm = 0;
  double at_s = 0;  // simulated time (the flight starts at 0)
  bool applied = false;
};

enum class InjectionKind {
  MotorOut,
  ArmJam,
  PoseNan,
  PoseJump,
  PoseFreeze,
  PoseLoss,
  SetpointStep,
  RadioLoss,
  RadioChannel,
  I2cError,
  Signal,
};
inline constexpr int kInjectionKinds = 11;
inline constexpr std::array<InjectionKind, kInjectionKinds> kAllInjectionKinds{
    InjectionKind::MotorOut,   InjectionKind::ArmJam,       InjectionKind::PoseNan,   InjectionKind::PoseJump,
    InjectionKind::PoseFreeze, InjectionKind::PoseLoss,     InjectionKind::SetpointStep, InjectionKind::RadioLoss,
    InjectionKind::RadioChannel, InjectionKind::I2cError,   InjectionKind::Signal};
// "motor-out", "arm-jam", "pose-nan", ... as typed after --inject.
const char* to_string(InjectionKind k);
bool is_pose_fault(InjectionKind k);
bool is_radio_fault(InjectionKind k);

struct Injection {
  InjectionKind kind = InjectionKind::MotorOut;
  double at_s = 0;                                   // simulated time (the flight starts at 0)
  double duration_s = 0;                             // pose-freeze, pose-loss, radio-loss, radio-channel
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // pose-jump, setpoint-step
  int arm = 0;                                       // motor-out, arm-jam
  int channel = 0;                                   // radio-channel
  double value = 0;                                  // radio-channel, normalised 0..1
  int address = 0, count = 0;                        // i2c-error
  int signal = 0;                                    // signal: the signal number
  bool nan_quaternion = false;                       // pose-nan:quaternion
  // True while a windowed fault is active at t (at_s <= t < at_s + duration_s).
  bool active(double t_s) const { return t_s + 1e-12 >= at_s && t_s < at_s + duration_s - 1e-12; }
};

// Parses one --inject value; throws InputError naming `option` and what was expected
// (ARM below `arms`, times finite and >= 0, durations > 0, ...).
Injection parse_injection(const std::string& text, int arms, const std::string& option = "SimFlightOptions.injections");
// The text parse_injection reads back to the same injection (for reproducing commands).
std::string format_injection(const Injection& f);

// Parses "motor-out:ARM@T_S" or "arm-jam:ARM@T_S" only; throws InputError naming `option`.
InjectedFailure parse_injected_failure(const std::string& text, int arms, const std::string& option = "SimFlightOptions.injections");

// Applies every not yet applied failure whose time has come (t >= at_s).
// Returns how many were applied now.
int apply_due_failures(std::vector<InjectedFailure>& failures, double t_s, plant::MomavPlant& plant);

}  // namespace momav::simulation
