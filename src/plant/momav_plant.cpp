#include "plant/momav_plant.hpp"

#include <cmath>
#include <fmt/format.h>

#include "io/errors.hpp"
#include "sizing/motor_model.hpp"

namespace momav::plant {
using namespace momav::core;
namespace {
const Airframe& checked(const Airframe& a, const hw::HardwareConfig& w) {
  if (a.arm_count() != w.arm_count)
    throw InputError(a.source_file, "arms",
                     fmt::format("the airframe has {} arms, but the hardware layout {} has {} motor slots", a.arm_count(),
                                 w.source_file, w.arm_count));
  std::array<bool, hw::kMaxArmSlots> on_board{};
  for (int k = 0; k < w.arm_controller_count; ++k)
    for (int arm : w.arm_controllers[std::size_t(k)].slot_arms)
      if (arm >= 0) on_board[std::size_t(arm)] = true;
  for (int i = 0; i < a.arm_count(); ++i)
    if (a.arms[std::size_t(i)].kind == ArmKind::Rotating && !on_board[std::size_t(i)])
      throw InputError(a.source_file, fmt::format("arms[{}]", i),
                       fmt::format("a rotating arm without an arm controller slot in {}", w.source_file));
  if (!a.mass_kg) throw InputError(a.source_file, "mass_kg", "missing (needed by the simulator)");
  if (!a.inertia_kg_m2) throw InputError(a.source_file, "inertia_kg_m2", "missing (needed by the simulator)");
  return a;
}
}  // namespace

MomavPlant::MomavPlant(const Airframe& airframe, const hw::HardwareConfig& wiring, PlantOptions o)
    : af_(checked(airframe, wiring)),
      wiring_(wiring),
      opts_(o),
      body_(*airframe.mass_kg, *airframe.inertia_kg_m2, airframe.gravity_m_s2),
      n_(airframe.arm_count()),
      motor_ctl_(wiring.failsafe_timeout_s, wiring.watchdog_hold_s, wiring.arm_count) {
  if (af_.motor.has_thrust()) opts_.motor.thrust_constant_N = af_.motor.thrust_constant_N;
  if (af_.motor.has_torque()) opts_.motor.torque_constant_Nm = af_.motor.torque_constant_Nm;
  if (!o.motor_file.empty()) {
    fitted_ = std::make_unique<sizing::MotorModel>(
        sizing::load_motor_model(o.motor_file).at_voltage(o.battery_open_circuit_V));
    opts_.motor.fitted = fitted_.get();
  }
  body_.state() = o.initial;
  if (o.ground) ground_ = std::make_unique<GroundContact>(*o.ground, airframe);  // legs, hull, motors, propellers
  for (int i = 0; i < n_; ++i) {
    const bool rotating = airframe.arms[std::size_t(i)].kind == ArmKind::Rotating;
    arms_[i] = ArmActuator(o.arm, o.physics_step_s, rotating ? o.initial_arm_angle_rad[i] : 0.0);
    motors_[i] = SimulatedMotor(opts_.motor);
    arm_slot_[i] = {-1, 0};
  }
  for (int s = 0; s < n_; ++s) slot_of_motor_[wiring.motor_slot_arms[s]] = s;
  for (int k = 0; k < wiring.arm_controller_count; ++k) {
    const auto& c = wiring.arm_controllers[k];
    ArmActuator* slot[2] = {nullptr, nullptr};
    for (int s = 0; s < 2; ++s) {
      if (c.slot_arms[s] < 0) continue;
      arm_slot_[c.slot_arms[s]] = {k, s};
      slot[s] = &arms_[c.slot_arms[s]];
    }
    arm_ctl_[k] = std::make_unique<SimArmController>(slot[0], slot[1], wiring.watchdog_hold_s);
  }
  bus_.attach(wiring.motor_address, &motor_ctl_);
  for (int k = 0; k < wiring.arm_controller_count; ++k) bus_.attach(wiring.arm_controllers[k].address, arm_ctl_[k].get());
}

MomavPlant::~MomavPlant() = default;

void MomavPlant::actuator_wrench(Eigen::Vector3d& f, Eigen::Vector3d& m) const {
  f.setZero();
  m.setZero();
  for (int i = 0; i < n_; ++i) {
    const Arm& arm = af_.arms[i];
    const Eigen::Vector3d n = arm.thrust_at_angle(arms_[i].angle());
    const Eigen::Vector3d fi = motors_[i].thrust_N() * n;
    f += fi;
    m += arm.position_m.cross(fi) + double(arm.spin) * motors_[i].torque_Nm() * n;
  }
}

void MomavPlant::advance(double dt) {
  const double h = opts_.physics_step_s;
  const int steps = std::max(1, int(std::lround(dt / h)));
  for (int k = 0; k < steps; ++k) {
    motor_ctl_.advance(t_);
    for (int c = 0; c < wiring_.arm_controller_count; ++c) arm_ctl_[c]->advance(t_);
    for (int i = 0; i < n_; ++i) {
      if (arm_slot_[i][0] >= 0) arms_[i].step(arm_ctl_[arm_slot_[i][0]]->setpoint(arm_slot_[i][1]));
      motors_[i].step(motor_ctl_.esc_throttle(slot_of_motor_[i]), h);
    }
    Eigen::Vector3d f, m;
    actuator_wrench(f, m);
    if (ground_) {
      for (int i = 0; i < n_; ++i) ground_->set_propeller_normal(i, af_.arms[std::size_t(i)].thrust_at_angle(arms_[i].angle()));
      ground_->add_wrench(body_.state(), t_, f, m);
    }
    body_.step(f, m, h);
    t_ += h;
  }
  // Telemetry as the ESCs report it.
  double total = 0;
  for (int i = 0; i < n_; ++i) total += motors_[i].current_A();
  const double volts = opts_.battery_open_circuit_V - opts_.battery_resistance_ohm * total;
  motor_ctl_.voltage_V = float(volts);
  for (int i = 0; i < n_; ++i) motors_[i].set_supply_V(volts);  // the next period's thrust at the terminal voltage
  for (int i = 0; i < n_; ++i) {
    motor_ctl_.current_A[slot_of_motor_[i]] = float(motors_[i].current_A());
    motor_ctl_.rpm[slot_of_motor_[i]] = float(motors_[i].rpm());
  }
  motor_ctl_.advance(t_);
  for (int c = 0; c < wiring_.arm_controller_count; ++c) arm_ctl_[c]->advance(t_);
}

}  // namespace momav::plant
