#include "simulation/motor_thrust_curve.hpp"

#include "io/data_paths.hpp"
#include "sizing/motor_model.hpp"

namespace momav::simulation {

std::shared_ptr<const flight::ThrustCurveMap> load_thrust_curve_map(const std::string& motor) {
  if (motor.empty() || motor == "linear") return nullptr;
  const sizing::MotorModel m = sizing::load_motor_model(io::resolve_data_file(motor, "configs/motors", ".yaml"));
  // Loaded at its reference voltage: thrust_extrapolated is T_ref there.
  return std::make_shared<const flight::ThrustCurveMap>([&m](double x) { return m.thrust_extrapolated(x); },
                                                        m.reference_voltage_V(),
                                                        m.voltage_dependence().thrust_exponent, m.name());
}

}  // namespace momav::simulation
