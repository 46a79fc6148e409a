#include "firmware_host/firmware_plant.hpp"

#include <cmath>

#include "io/errors.hpp"
#include "sizing/motor_model.hpp"

namespace momav::fw {
using namespace momav::core;
namespace {
const Airframe& checked(const Airframe& a) {
  if (a.arm_count() != hw::kMomavArms || !a.all_rotating())
    throw InputError(a.source_file, "arms", "the simulator needs 6 rotating arms");
  if (!a.mass_kg) throw InputError(a.source_file, "mass_kg", "missing (needed by the simulator)");
  if (!a.inertia_kg_m2) throw InputError(a.source_file, "inertia_kg_m2", "missing (needed by the simulator)");
  return a;
}
FirmwareRigOptions wired(FirmwareRigOptions r, const hw::HardwareConfig& w) {
  r.motor_address = w.motor_address;
  for (int k = 0; k < hw::kArmControllers; ++k) r.arm_addresses[k] = w.arm_controllers[k].address;
  return r;
}
}  // namespace

FirmwarePlant::FirmwarePlant(const Airframe& airframe, const hw::HardwareConfig& wiring, plant::PlantOptions o,
                             FirmwareRigOptions r)
    : af_(checked(airframe)),
      wiring_(wiring),
      opts_(o),
      body_(*airframe.mass_kg, *airframe.inertia_kg_m2, airframe.gravity_m_s2),
      rig_(wired(std::move(r), wiring)),
      battery_V_(o.battery_open_circuit_V) {
  if (af_.motor.has_thrust()) opts_.motor.thrust_constant_N = af_.motor.thrust_constant_N;
  if (af_.motor.has_torque()) opts_.motor.torque_constant_Nm = af_.motor.torque_constant_Nm;
  if (!o.motor_file.empty()) {
    fitted_ = std::make_unique<sizing::MotorModel>(
        sizing::load_motor_model(o.motor_file).at_voltage(o.battery_open_circuit_V));
    opts_.motor.fitted = fitted_.get();
  }
  body_.state() = o.initial;
  if (o.ground) ground_ = std::make_unique<plant::GroundContact>(*o.ground, airframe);  // legs, hull, motors, propellers
  for (int i = 0; i < hw::kMomavArms; ++i) motors_[i] = plant::SimulatedMotor(opts_.motor);
  for (int s = 0; s < hw::kMomavArms; ++s) slot_of_motor_[wiring.motor_slot_arms[s]] = s;
  for (int k = 0; k < hw::kArmControllers; ++k)
    for (int s = 0; s < 2; ++s) {
      const int arm = wiring.arm_controllers[k].slot_arms[s];
      arm_slot_[arm] = {k, s};
      rig_.set_arm_angle_rad(k, s, o.initial_arm_angle_rad[arm]);
    }
  update_telemetry();  // the resting drone's, for the boards' first ESC replies
}

FirmwarePlant::~FirmwarePlant() = default;

double FirmwarePlant::arm_angle_rad(int arm) const { return rig_.arm_angle_rad(arm_slot_[arm][0], arm_slot_[arm][1]); }

void FirmwarePlant::advance(double dt) {
  const double h = opts_.physics_step_s;
  const int steps = dt > 0 ? std::max(1, int(std::lround(dt / h))) : 0;
  for (int k = 0; k < steps; ++k) {
    rig_.advance(h);
    for (int i = 0; i < hw::kMomavArms; ++i) motors_[i].step(rig_.esc(slot_of_motor_[i]).throttle(), h);
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
    for (int i = 0; i < hw::kMomavArms; ++i) {
      const Arm& arm = af_.arms[i];
      const Eigen::Vector3d n = arm.thrust_at_angle(arm_angle_rad(i));
      const Eigen::Vector3d fi = motors_[i].thrust_N() * n;
      f += fi;
      m += arm.position_m.cross(fi) + double(arm.spin) * motors_[i].torque_Nm() * n;
      if (ground_) ground_->set_propeller_normal(i, n);
    }
    if (ground_) ground_->add_wrench(body_.state(), t_, f, m);
    body_.step(f, m, h);
    t_ += h;
    double total = 0;
    for (const auto& mo : motors_) total += mo.current_A();
    consumed_mAh_ += total * h / 3.6;
    update_telemetry();
  }
}

void FirmwarePlant::update_telemetry() {
  double total = 0;
  for (const auto& mo : motors_) total += mo.current_A();
  battery_V_ = opts_.battery_open_circuit_V - opts_.battery_resistance_ohm * total;
  for (auto& mo : motors_) mo.set_supply_V(battery_V_);  // the next step's thrust at the terminal voltage
  for (int i = 0; i < hw::kMomavArms; ++i) {
    EscMeasurement e;
    e.voltage_V = battery_V_;
    e.current_A = motors_[i].current_A();
    e.rpm = motors_[i].rpm();
    e.consumption_mAh = consumed_mAh_ / hw::kMomavArms;
    e.temperature_C = 30.0;
    rig_.set_esc_measurement(slot_of_motor_[i], e);
  }
}

}  // namespace momav::fw
