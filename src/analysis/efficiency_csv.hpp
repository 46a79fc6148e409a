#pragma once
// Reading orientation-map CSVs back: the efficiency maps that
// write_efficiency_csv writes (roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,
// status,X1,X2,thrust_per_weight_i...) and any other CSV with roll_deg,
// pitch_deg and status columns (feasibility maps). Every other numeric
// column is kept as a metric; an empty cell is "no value" (not optimal).
// Errors are InputError("<file>", "line L, column C (name)", problem).
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/efficiency.hpp"

namespace momav::analysis {

enum class PointStatus { Feasible, Infeasible, Failed };

struct MapSample {
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  Eigen::Vector3d up_body = Eigen::Vector3d::UnitZ();  // world up in the body frame
  PointStatus status = PointStatus::Feasible;
};

// One map over orientations, whatever wrote it.
struct OrientationMap {
  std::string source;  // file it was read from ("" when built in memory)
  std::string name;    // geometry / map name, for titles
  std::vector<MapSample> samples;
  std::vector<std::string> metric_names;           // in file order
  std::map<std::string, std::vector<double>> metrics;  // NaN where empty
  // Regular roll x pitch grid (roll outer loop, pitch inner), as the paper's.
  bool is_grid = false;
  std::vector<double> roll_values, pitch_values;  // ascending, when is_grid

  bool has_metric(const std::string& m) const { return metrics.count(m) > 0; }
  const std::vector<double>& metric(const std::string& m) const;  // throws InputError if absent
  std::size_t count(PointStatus s) const;
};

// Parses "optimal" / "feasible" -> Feasible, "infeasible" -> Infeasible,
// "solver_failed" / "failed" -> Failed; nullopt otherwise.
std::optional<PointStatus> parse_point_status(const std::string& s);

OrientationMap read_orientation_csv(const std::string& path);
// Same from text; `origin` names the source in messages.
OrientationMap parse_orientation_csv(const std::string& text, const std::string& origin);
// Sets is_grid, roll_values and pitch_values of a map built in memory (as the
// readers do): a regular roll x pitch grid is drawn as a raster.
void detect_orientation_grid(OrientationMap& map);
// In-memory conversion of a computed efficiency map (metrics X1, X2).
OrientationMap orientation_map_from(const EfficiencyMap& map);
// Geometry name of a CSV file written by `momav efficiency`:
// ".../efficiency_oct_rot_unidirectional.csv" -> "oct_rot"; other files: their stem.
std::string map_name_from_path(const std::string& path);

}  // namespace momav::analysis
