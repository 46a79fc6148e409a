#pragma once
// The flight's thrust-curve map (flight/allocation/thrust_curve_map.hpp) from a
// fitted motor file (configs/motors/NAME.yaml or a path; sizing/motor_model.hpp
// parses motor files, and this is the first layer above both sizing and flight):
// T_ref(x) is the file's curve at its own voltage (monotone cubics, end tangents,
// never below 0), V_ref its voltage_V, the exponent its voltage_model's (1 without).
// `momav fly` (--sim and --bus), `momav sitl` and the simulated flights use it.
#include <memory>
#include <string>

#include "flight/allocation/thrust_curve_map.hpp"

namespace momav::simulation {

// "" or "linear": nullptr (the allocator's linear constants). InputError naming
// the file and field for a bad file.
std::shared_ptr<const flight::ThrustCurveMap> load_thrust_curve_map(const std::string& motor);

}  // namespace momav::simulation
