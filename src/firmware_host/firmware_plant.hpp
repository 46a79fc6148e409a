#pragma once
// The simulated drone behind the boards' real firmware: a FirmwareRig (the
// four boards, their ESCs, encoders and arm motors) wired per the hardware
// file to six motors on a rigid body with the airframe's mass and inertia,
// landing legs on the ground, and a battery with internal resistance. The
// rig is the flight computer's bus. What each motor gets is what its ESC
// makes of the firmware's DShot frames; each arm turns as its DC motor does
// under the firmware's PID; the ESCs report the motors' current and rpm and
// the battery's voltage through the firmware's telemetry path.
#include <array>
#include <memory>

#include "core/airframe.hpp"
#include "firmware_host/firmware_rig.hpp"
#include "hardware/hardware_config.hpp"
#include "plant/ground_contact.hpp"
#include "plant/momav_plant.hpp"
#include "plant/simulated_motor.hpp"
#include "plant/rigid_body.hpp"

namespace momav::fw {

class FirmwarePlant {
 public:
  // plant: physics step, motors, battery, initial state, ground (as MomavPlant);
  // its `arm` (delay-and-rate) parameters are not used: the arms are the rig's.
  FirmwarePlant(const core::Airframe& airframe, const hw::HardwareConfig& wiring, plant::PlantOptions plant,
                FirmwareRigOptions rig);
  ~FirmwarePlant();
  FirmwarePlant(const FirmwarePlant&) = delete;
  FirmwarePlant& operator=(const FirmwarePlant&) = delete;

  FirmwareRig& rig() { return rig_; }
  hw::I2cBus& bus() { return rig_; }
  void advance(double dt_s);
  double time_s() const { return t_; }
  const plant::RigidBodyState& state() const { return body_.state(); }
  plant::RigidBodyState& mutable_state() { return body_.state(); }
  const plant::GroundContact* ground() const { return ground_.get(); }
  double arm_angle_rad(int arm) const;
  const plant::SimulatedMotor& motor(int arm) const { return motors_[arm]; }
  int motor_slot(int arm) const { return slot_of_motor_[arm]; }
  double battery_voltage_V() const { return battery_V_; }
  void set_battery_voltage(double v) { opts_.battery_open_circuit_V = v; }

 private:
  void update_telemetry();
  const core::Airframe& af_;
  hw::HardwareConfig wiring_;
  plant::PlantOptions opts_;
  std::unique_ptr<sizing::MotorModel> fitted_;
  plant::RigidBody body_;
  FirmwareRig rig_;
  std::array<plant::SimulatedMotor, hw::kMomavArms> motors_;
  std::array<int, hw::kMomavArms> slot_of_motor_{};
  std::array<std::array<int, 2>, hw::kMomavArms> arm_slot_{};
  std::unique_ptr<plant::GroundContact> ground_;
  double t_ = 0, battery_V_ = 0, consumed_mAh_ = 0;
};

}  // namespace momav::fw
