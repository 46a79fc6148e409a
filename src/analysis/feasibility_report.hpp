#pragma once
// The machine-readable summary of a feasibility map: the document
// `momav feasibility --json` prints and the Python module's
// FeasibilityResult.summary holds (one place for both).
#include <nlohmann/json.hpp>

#include "analysis/feasibility.hpp"
#include "core/airframe.hpp"

namespace momav::analysis {

// name, file, grid, mass_kg, weight_N, max_thrust_N, unidirectional, objective,
// orientations, feasible, feasible_fraction, min_force_margin_N,
// min_torque_margin_Nm (null without margins), their orientations, error
// bounds and attainable_set (with margins, when all are feasible), X2_min,
// infeasible and failed orientations, ipopt_solves.
nlohmann::json feasibility_summary_json(const core::Airframe& af, const core::OrientationGrid& grid, const FeasibilityOptions& opt,
                                        const FeasibilityMap& map, const FeasibilitySummary& s);

}  // namespace momav::analysis
