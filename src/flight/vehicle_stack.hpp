#pragma once
// The drone's flight software, put together once: from an airframe file, a
// link to the controller boards and a pose source, the allocator (the
// airframe's allocator: settings), the pose controller (pose_controller:
// gains, inertia), the flight loop with its failure detector (the hardware
// file's failure_detection:), the set-point relaxation after a failure
// (flight: setpoint_relaxation:) and, with a transmitter, the operator logic.
// The simulated flight (simulation/sim_flight.hpp) and `momav fly --bus` both
// build the drone this way, so what flies in simulation is what flies on the
// drone (as Drake's diagram wires a plant and its controller, the caller
// wires this stack to a link: the real I2C bus or the plant's simulated one).
#include <memory>
#include <string>

#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "flight/allocation/allocator.hpp"
#include "flight/allocation/thrust_curve_map.hpp"
#include "flight/flight_log.hpp"
#include "flight/flight_loop.hpp"
#include "flight/operator/operator_logic.hpp"
#include "flight/pose_controller.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "hardware/hardware_config.hpp"
#include "hardware/momav_link.hpp"

namespace momav::flight {

struct VehicleStackOptions {
  AllocatorKind allocator = AllocatorKind::Sqp;
  FlightLoopOptions loop;  // its failure_detection is taken from the hardware file
  // A transmitter (operator_logic.hpp): both set or both null; they must
  // outlive the stack. Then arming is by switch and set-points come from the sticks.
  const RemoteConfig* remote = nullptr;
  RadioSource* radio = nullptr;
  // The motors' thrust curve (flight/allocation/thrust_curve_map.hpp; the airframe file's motor.model):
  // the allocator then solves in thrust, its full scale the curve's thrust at throttle 1 at the map's
  // fallback voltage (torque constant scaled with it: drag torque in proportion to thrust; the throttle
  // band's lower edge upl at least the thrust the curve gives at throttle upl), and each
  // motor's thrust is sent as the curve's throttle at the measured battery voltage. null: the
  // allocator's throttles are sent as they are (the airframe's linear constants).
  std::shared_ptr<const ThrustCurveMap> thrust_curve;
};

// The airframe file as the flight stack needs it: the path, the model (with
// mass) and the file as read once, whose sections (allocator, pose_controller,
// flight, ground_contact) each layer takes from it.
struct FlyableAirframe {
  std::string path;
  core::Airframe airframe;
  core::AirframeFile file;
};
// Checks that the airframe of a file already read can fly: mass_kg present
// (InputError naming the file and field otherwise).
FlyableAirframe flyable_airframe(const core::AirframeFile& file);
// Reads `path` once and checks it as above.
FlyableAirframe load_flyable_airframe(const std::string& path);

// The airframe's arms must match the hardware's slots one to one (the real
// drone: six); otherwise InputError naming both counts.
void check_arm_slots(const core::Airframe& airframe, const std::string& airframe_path, const hw::HardwareConfig& hardware);

class VehicleStack {
 public:
  // `link`, `pose`, `setpoints` and `log` must outlive the stack.
  VehicleStack(const FlyableAirframe& airframe, const hw::HardwareConfig& hardware, hw::MomavLink& link,
               PoseSource& pose, const SetpointSource& setpoints, FlightLog& log, const VehicleStackOptions& options);
  ~VehicleStack();

  const core::Airframe& airframe() const { return af_.airframe; }
  const std::string& airframe_path() const { return af_.path; }
  const core::AirframeFile& airframe_file() const { return af_.file; }
  Allocator& allocator() { return *alloc_; }
  PoseController& controller() { return *pid_; }
  FlightLoop& loop() { return *loop_; }
  const FlightLoop& loop() const { return *loop_; }
  OperatorLogic* operator_logic() { return op_.get(); }
  const OperatorLogic* operator_logic() const { return op_.get(); }
  const SetpointRelaxation& setpoint_relaxation() const { return *relax_; }
  // The airframe the allocator solves on (the file's, or with the thrust curve's constants).
  const core::Airframe& allocation_airframe() const { return alloc_af_; }
  const ThrustCurveMap* thrust_curve() const { return curve_.get(); }

 private:
  FlyableAirframe af_;
  core::Airframe alloc_af_;
  std::shared_ptr<const ThrustCurveMap> curve_;
  std::unique_ptr<Allocator> alloc_;
  std::unique_ptr<PoseController> pid_;
  std::unique_ptr<FlightLoop> loop_;
  std::unique_ptr<OperatorLogic> op_;
  std::unique_ptr<SetpointRelaxation> relax_;
};

}  // namespace momav::flight
