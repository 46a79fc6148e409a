#pragma once
// The simulated drone behind the simulated bus: firmware-like controllers on
// a SimulatedI2cBus (one motor controller, the hardware file's arm
// controllers), wired (per the hardware file) to the airframe's 4-12 arm
// actuators and motors (a fixed arm's actuator stays at angle 0) on a rigid body with the airframe's mass and
// inertia, and a battery with internal resistance. advance(dt) integrates
// with a fixed physics step. No allocation after construction.
#include <array>
#include <memory>
#include <string>

#include "core/airframe.hpp"
#include "hardware/hardware_config.hpp"
#include "hardware/simulated_i2c_bus.hpp"
#include "plant/arm_actuator.hpp"
#include "plant/ground_contact.hpp"
#include "plant/simulated_motor.hpp"
#include "plant/rigid_body.hpp"
#include "plant/simulated_controllers.hpp"

namespace momav::sizing {
class MotorModel;
}

namespace momav::plant {

struct PlantOptions {
  double physics_step_s = 0.001;
  ArmActuatorParams arm;
  MotorParams motor;                 // thrust/torque constants overwritten from the airframe when it has them
  std::string motor_file;            // optional fitted motor model (configs/motors/*.yaml), at the battery voltage
  double battery_open_circuit_V = 25.0;
  double battery_resistance_ohm = 0.02;
  RigidBodyState initial;
  std::array<double, hw::kMaxArmSlots> initial_arm_angle_rad{};  // arm order
  std::optional<GroundContactParams> ground;  // landing legs on the ground (ground_contact.hpp); none: no ground
};

class MomavPlant {
 public:
  // The airframe must have mass and inertia, and as many arms as the hardware
  // has motor slots, every rotating arm on an arm controller slot (InputError otherwise).
  MomavPlant(const core::Airframe& airframe, const hw::HardwareConfig& wiring, PlantOptions options = {});
  MomavPlant(const MomavPlant&) = delete;
  MomavPlant& operator=(const MomavPlant&) = delete;
  ~MomavPlant();

  hw::SimulatedI2cBus& bus() { return bus_; }
  void advance(double dt_s);
  double time_s() const { return t_; }
  const RigidBodyState& state() const { return body_.state(); }
  RigidBodyState& mutable_state() { return body_.state(); }

  SimMotorController& motor_controller() { return motor_ctl_; }
  SimArmController& arm_controller(int k) { return *arm_ctl_[k]; }
  int arm_count() const { return n_; }
  const ArmActuator& arm(int i) const { return arms_[i]; }
  const SimulatedMotor& motor(int i) const { return motors_[i]; }
  // Battery open-circuit voltage (fault injection: a flat battery).
  void set_battery_voltage(double v) { opts_.battery_open_circuit_V = v; }
  // Fault injection (plant/simulated_motor.hpp, plant/arm_actuator.hpp): arm i's
  // motor stops, or arm i jams where it is.
  void fail_motor(int arm) { motors_.at(std::size_t(arm)).fail(); }
  void jam_arm(int arm) { arms_.at(std::size_t(arm)).jam(); }
  // Body-frame force and torque the actuators produce right now.
  void actuator_wrench(Eigen::Vector3d& force_b, Eigen::Vector3d& torque_b) const;
  const GroundContact* ground() const { return ground_.get(); }

 private:
  const core::Airframe& af_;
  hw::HardwareConfig wiring_;
  PlantOptions opts_;
  std::unique_ptr<sizing::MotorModel> fitted_;
  RigidBody body_;
  int n_ = 0;  // arms
  std::array<ArmActuator, hw::kMaxArmSlots> arms_;
  std::array<SimulatedMotor, hw::kMaxArmSlots> motors_;
  std::array<int, hw::kMaxArmSlots> slot_of_motor_{};            // arm -> wire slot on the motor controller
  std::array<std::array<int, 2>, hw::kMaxArmSlots> arm_slot_{};  // arm -> (controller, slot); controller -1: fixed
  hw::SimulatedI2cBus bus_;
  SimMotorController motor_ctl_;
  std::array<std::unique_ptr<SimArmController>, hw::kMaxArmControllers> arm_ctl_;  // first arm_controller_count
  std::unique_ptr<GroundContact> ground_;
  double t_ = 0;
};

}  // namespace momav::plant
