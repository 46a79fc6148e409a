#pragma once
// What an airframe needs to fly (`momav fly --sim`) beyond its arm vectors,
// for the airframe files `momav family --out` and `momav design --out`
// write, taken from a reference airframe file (the real drone,
// geometries/momav.yaml) and scaled to this airframe (docs/airframe-format.md):
//
//   motor        the reference's motor (constants and fitted model), when not given
//   spin         alternating -1, +1 by arm index, when an arm has none
//   mass_kg      m = m_ref N / N_ref (the reference's mass per arm: each arm
//                brings a motor, a propeller, an arm actuator and its share
//                of the body; the thrust-to-weight ratio stays the reference's)
//   inertia_kg_m2  I = k sum_i (m / N) (|r_i|^2 1 - r_i r_i^T), diagonal: the
//                arms as point masses at the motors, k = trace(I_ref) / trace
//                of the same sum for the reference (k < 1: mass nearer the centre)
//   pose_controller  the reference's gains, position P, I, D, integral_limit_N
//                and max_force_N times m / m_ref, orientation P, I, D,
//                integral_limit_Nm and max_torque_Nm times J / J_ref (J the
//                mean principal inertia): the same closed-loop accelerations
//   ground_contact  three legs at azimuths 0, 120, 240 deg, radius and depth
//                below the body origin the reference's legs' times R / R_ref
//                (R the largest motor distance); stiffness and damping times
//                m / m_ref (the same natural frequency and damping ratio)
//   allocator, flight  the reference's sections as they are
//
// What the airframe already has (motor, spin, mass, inertia) is kept.
#include <string>
#include <vector>

#include "core/airframe.hpp"

namespace momav::design {

struct FlightDefaults {
  std::vector<std::string> notes;  // one line per default used (for stderr)
  std::string sections_yaml;       // pose_controller, ground_contact, allocator, flight: appended to the file
};

// Completes `af` (motor, spin, mass, inertia) and returns the sections to
// append. Throws InputError naming the reference file when it lacks what is
// needed (mass_kg, inertia_kg_m2, ground_contact.legs_m, ...).
FlightDefaults complete_for_flight(core::Airframe& af, const std::string& reference_path);

}  // namespace momav::design
