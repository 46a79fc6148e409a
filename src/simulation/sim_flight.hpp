#pragma once
// A whole flight in simulation: the flight loop driving the simulated bus of
// a MomavPlant, the pose taken from the model. `fast` runs it as fast as the
// machine can (same fixed step); otherwise ticks are paced to real time.
// Tests reach in between ticks (on_tick) to inject faults.
#include <array>
#include <functional>
#include <random>
#include <memory>
#include <string>

#include "simulation/fault_injection.hpp"
#include "simulation/faulty_i2c_bus.hpp"
#include "simulation/sim_receiver.hpp"
#include "simulation/stepped_setpoints.hpp"
#include "flight/flight_loop.hpp"
#include "flight/vehicle_stack.hpp"
#include "simulation/sim_mocap_pose_source.hpp"
#include "flight/flight_outcome.hpp"
#include "flight/operator/operator_logic.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "flight/takeoff_landing.hpp"
#include "hardware/hardware_config.hpp"
#include "plant/momav_plant.hpp"

namespace momav::simulation {

// Motion-capture imperfections for simulated flights (default: none).
struct SimPoseOptions {
  int latency_ticks = 0;         // the pose handed to the loop is this many ticks old
  double noise_position_m = 0;   // Gaussian sigma per axis
  double noise_angle_rad = 0;    // Gaussian sigma of a small rotation per axis
  unsigned seed = 1;
};

// The model's pose as a pose source; can be frozen (stops delivering) to test
// the stale-pose failsafe. No allocation after construction.
class SimPoseSource final : public flight::PoseSource {
 public:
  static constexpr int kMaxLatencyTicks = 64;
  SimPoseSource(const plant::MomavPlant& plant, SimPoseOptions o = {});
  bool poll(flight::PoseSample& out) override;
  const char* name() const override { return "sim"; }
  bool frozen = false;

 private:
  const plant::MomavPlant& plant_;
  SimPoseOptions o_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<flight::PoseSample, kMaxLatencyTicks + 1> delay_{};
  int head_ = 0, filled_ = 0;
  std::uint64_t seq_ = 0;
};

struct SimFlightOptions {
  std::string airframe = "momav";                   // geometries/ name or path
  // The airframe file when the caller has read it already (then `airframe` is not read again).
  std::shared_ptr<const core::AirframeFile> airframe_file;
  std::string hardware = "configs/hardware/momav.yaml";
  // When the airframe's arm count differs from the hardware file's slots (the
  // real drone's file: six), fly it on the file's simulation_layout
  // (hardware_config.hpp) for its arms; false: the file must match (InputError).
  bool fit_hardware_to_airframe = true;
  flight::AllocatorKind allocator = flight::AllocatorKind::Sqp;
  flight::FlightLoopOptions loop;
  plant::PlantOptions plant;
  // The flight's motor model, for its thrust-to-throttle map (flight/allocation/thrust_curve_map.hpp):
  // "plant" (default) the simulated motors' file (plant.motor_file; none when they are linear),
  // "linear" none (the allocator's throttles sent as they are), else a motor file (configs/motors/NAME).
  std::string flight_motor = "plant";
  SimPoseOptions pose;
  // Realistic motion capture (plant/mocap_model.hpp) through the NatNet
  // pipeline instead of `pose`. An occlusion with a negative start
  // is put in the middle of the flight.
  bool use_mocap = false;
  plant::MocapOptions mocap;
  bool fast = true;
  double max_duration_s = 0;  // 0: the trajectory's duration + 1 s (with a radio: required)
  // Start on the ground (landing legs of the airframe's ground_contact:), disarmed,
  // arms at rest; without a radio the set-points are flown from the ground and
  // back (takeoff_landing.hpp). false: start hovering at the first set-point.
  bool start_on_ground = false;
  // Radio operation (operator_logic.hpp): both set, they must outlive the SimFlight.
  const flight::RemoteConfig* remote = nullptr;
  flight::RadioSource* radio = nullptr;
  std::vector<InjectedFailure> inject;  // failures injected into the plant at their times
  // Faults of every kind (simulation/fault_injection.hpp), each where the real one enters:
  // motor-out/arm-jam join `inject`; pose faults need use_mocap; radio faults a remote_script;
  // setpoint-step a flight without a radio. InputError naming SimFlightOptions.injections otherwise.
  std::vector<Injection> injections;
  // A scripted transmitter (needs `remote`, instead of `radio`): heard through a simulated
  // receiver's bytes (simulation/sim_receiver.hpp). Must outlive the SimFlight.
  const flight::RemoteScript* remote_script = nullptr;
  // signal:NAME injections: true = raise() the signal in this process (its handlers must be
  // installed: io::install_flight_signal_handlers); false = io::raise_flight_signal (tests).
  bool signals_to_process = false;
  // After the loop has ended with the drone off the ground (motors cut in the air), let the plant
  // fall on until it rests (at most 5 s), so the ground truth has the real impact (the outcome is
  // unchanged: it judges a cut by its height). false: the simulation stops where the loop ended.
  bool fall_after_cut = false;
};

// What the simulated drone really did, from the plant's state and contact model rather than
// from what the flight software measured or logged: the independent check of a flight's
// outcome (tests, `momav bench safety`). Errors are against the set-point the loop flew each
// armed tick; a crash by the truth is a touchdown faster than `touchdown_speed_m_s` while
// armed, the motors stopped more than `cut_height_m` above the true arming height, or any part
// but a leg tip touching the ground while armed (plant/ground_contact.hpp).
struct GroundTruth {
  double max_position_error_m = 0, max_orientation_error_deg = 0;  // true pose vs set-point, armed ticks
  double longest_position_excursion_s = 0;     // longest run of armed ticks with the true position error > 0.5 m
  double longest_orientation_excursion_s = 0;  // ... orientation error > 30 deg
  double max_armed_touchdown_speed_m_s = 0;    // fastest touchdown while armed (after take-off)
  double max_touchdown_speed_m_s = 0;          // fastest touchdown after take-off, armed or not
  double motors_stopped_height_m = 0;          // true height over the arming height at the last armed tick
  bool ever_armed = false;
  // A part other than a leg tip (propeller, motor, hull) touched the ground while armed: a crash.
  bool frame_contact_while_armed = false;
  std::string frame_contact;  // the first such contact, e.g. "propeller 2 at 35.204 s"
  bool crashed = false, lost_control = false;  // by the thresholds of OutcomeThresholds
};

// Time a flight has after its time limit to land before the motors stop.
inline constexpr double kLandingBudgetS = 30.0;

class SimFlight {
 public:
  // `setpoints` must outlive the SimFlight.
  SimFlight(const SimFlightOptions& options, const flight::SetpointSource& setpoints);
  ~SimFlight();
  // Runs until the loop ends (trajectory complete, fault, signal) or the
  // time limit; on_tick(t) is called before every tick.
  void run(const std::function<void(double t_s)>& on_tick = {});

  plant::MomavPlant& plant() { return *plant_; }
  SimPoseSource& pose_source() { return *pose_; }
  SimMocapPoseSource* mocap_pose_source() { return mocap_.get(); }  // null unless use_mocap
  const SimMocapPoseSource* mocap_pose_source() const { return mocap_.get(); }
  flight::FlightLoop& loop() { return stack_->loop(); }
  flight::FlightLog& log() { return log_; }
  const core::Airframe& airframe() const { return stack_->airframe(); }
  // The airframe the allocator solves on (with the thrust curve's constants when the flight has one).
  const core::Airframe& allocation_airframe() const { return stack_->allocation_airframe(); }
  // The board layout flown: the hardware file, or its simulation_layout for the airframe's arms.
  const hw::HardwareConfig& hardware() const { return hw_; }
  flight::Allocator& allocator() { return stack_->allocator(); }
  flight::PoseController& controller() { return stack_->controller(); }
  long ticks() const { return ticks_; }
  flight::OperatorLogic* operator_logic() { return stack_->operator_logic(); }
  // Arming, take-off, landing, link losses (ground truth from the contact model).
  flight::FlightOutcome outcome() const;
  // The truth about the flight (above), with the thresholds of the outcome.
  GroundTruth ground_truth(const flight::OutcomeThresholds& t = {}) const;
  const std::vector<InjectedFailure>& injected() const { return o_.inject; }
  const std::vector<Injection>& injections() const { return o_.injections; }
  const FaultyI2cBus& faulty_bus() const { return *faulty_bus_; }
  SimReceiver* receiver() { return receiver_.get(); }  // null unless remote_script
  // After a detected failure (airframe file's flight: setpoint_relaxation:).
  const flight::SetpointRelaxation& setpoint_relaxation() const { return stack_->setpoint_relaxation(); }

 private:
  SimFlightOptions o_;
  flight::FlyableAirframe airframe_;  // the plant and the stack refer to it
  hw::HardwareConfig hw_;
  const flight::SetpointSource& sp_;
  std::unique_ptr<plant::MomavPlant> plant_;
  std::unique_ptr<FaultyI2cBus> faulty_bus_;  // between the plant's bus and the link: i2c-error injections
  std::unique_ptr<hw::MomavLink> link_;
  std::unique_ptr<SimReceiver> receiver_;
  std::unique_ptr<SteppedSetpoints> stepped_;
  std::vector<Injection> signals_;  // signal injections not yet delivered
  std::unique_ptr<SimPoseSource> pose_;
  std::unique_ptr<SimMocapPoseSource> mocap_;
  flight::FlightLog log_;
  std::unique_ptr<flight::TakeoffLandingSetpoints> grounded_;
  std::unique_ptr<flight::VehicleStack> stack_;  // the drone's flight software (flight/vehicle_stack.hpp)
  long ticks_ = 0;
  // Ground truth per armed tick (record_truth).
  void record_truth(double t_s);
  double truth_max_p_ = 0, truth_max_r_deg_ = 0, p_over_since_ = -1, r_over_since_ = -1;
  double p_over_longest_ = 0, r_over_longest_ = 0;
  double first_armed_z_ = 0, last_armed_z_ = 0, last_armed_t_ = -1;
  bool truth_armed_ = false;
};

}  // namespace momav::simulation
