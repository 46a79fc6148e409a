#pragma once
// Human and machine-readable summaries of efficiency maps.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/efficiency.hpp"

namespace momav::analysis {

// File name of a map: efficiency_<name>[_unidirectional][_max<F>N][_filelimits][_minmax].csv
std::string efficiency_csv_name(const std::string& name, const EfficiencyOptions& opt);
// {"roll_deg", "pitch_deg", "gravity_body": [..]} of grid point k.
nlohmann::json orientation_json(const core::OrientationGrid& grid, std::size_t k);
// One geometry's summary: name, orientations, feasible, infeasible, failed,
// X1 {min, max, argmin, argmax}, X2 likewise (null when nothing is feasible).
nlohmann::json summary_json(const EfficiencySummary& s, const core::OrientationGrid& grid, const EfficiencyOptions& opt);
// The printed table.
std::string summary_table(const std::vector<EfficiencySummary>& s, const core::OrientationGrid& grid);

}  // namespace momav::analysis
