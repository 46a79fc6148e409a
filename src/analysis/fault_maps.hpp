#pragma once
// Per-case orientation maps of a fault analysis (analysis/fault_analysis.hpp)
// for `momav faults --out DIR`: one map per case (intact, each failure) with
// the hover status and the limited allocation's X1 and X2 at every grid
// orientation, as an in-memory OrientationMap (for the composite figure,
// render/fault_figure.hpp) and as a CSV that `momav plot` reads back
// (roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2; empty metric cells
// where hover is not feasible).
#include <string>

#include "analysis/efficiency_csv.hpp"
#include "analysis/fault_analysis.hpp"

namespace momav::analysis {

// "intact", "motor_2", "motors_1_4", "arm_3_jam": the case's part of a file name.
std::string fault_case_slug(const FaultCase& c);
// The case's map; its name is "<airframe>: <case label>".
OrientationMap fault_case_map(const FaultReport& r, const FaultCase& c);
// Writes the case's map atomically.
void write_fault_case_csv(const FaultReport& r, const FaultCase& c, const std::string& path);

}  // namespace momav::analysis
