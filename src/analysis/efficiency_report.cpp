#include "analysis/efficiency_report.hpp"

#include <fmt/format.h>

#include "core/hover_option_names.hpp"

namespace momav::analysis {
using namespace momav::core;

std::string efficiency_csv_name(const std::string& name, const EfficiencyOptions& opt) {
  std::string s = "efficiency_" + name;
  if (opt.unidirectional) s += "_unidirectional";
  if (opt.max_thrust_N > 0) s += fmt::format("_max{:g}N", opt.max_thrust_N);
  if (opt.file_limits) s += "_filelimits";
  if (opt.objective == HoverObjective::MinMax) s += "_minmax";
  return s + ".csv";
}

nlohmann::json orientation_json(const OrientationGrid& grid, std::size_t k) {
  const Orientation& o = grid.points[k];
  const Eigen::Vector3d g = -o.up_body;
  return {{"roll_deg", o.roll_deg}, {"pitch_deg", o.pitch_deg}, {"gravity_body", {g.x(), g.y(), g.z()}}};
}

nlohmann::json summary_json(const EfficiencySummary& s, const OrientationGrid& grid, const EfficiencyOptions& opt) {
  nlohmann::json j;
  j["name"] = s.name;
  j["grid"] = grid.spec;
  j["orientations"] = s.orientations;
  j["feasible"] = s.feasible;
  j["infeasible"] = s.infeasible;
  j["failed"] = s.failed;
  j["unidirectional"] = opt.unidirectional;
  j["objective"] = hover_objective_name(opt.objective);
  j["max_thrust_N"] = opt.max_thrust_N > 0 ? nlohmann::json(opt.max_thrust_N) : nlohmann::json(nullptr);
  auto metric = [&](const MetricExtremes& e) -> nlohmann::json {
    if (!s.any_feasible()) return nullptr;
    return {{"min", e.min}, {"max", e.max}, {"argmin", orientation_json(grid, e.argmin)},
            {"argmax", orientation_json(grid, e.argmax)}};
  };
  j["X1"] = metric(s.X1);
  j["X2"] = metric(s.X2);
  return j;
}

std::string summary_table(const std::vector<EfficiencySummary>& list, const OrientationGrid& grid) {
  std::string out = fmt::format("grid {} ({} orientations); argmin = (roll, pitch) in degrees, yaw 0\n",
                                grid.spec, grid.points.size());
  out += fmt::format("{:<12} {:>9}  {:>6} {:>6} {:>16}  {:>6} {:>6} {:>16}\n", "geometry", "feasible", "X1min",
                     "X1max", "X1 argmin", "X2min", "X2max", "X2 argmin");
  for (const auto& s : list) {
    const std::string feas = fmt::format("{:.1f}%", 100.0 * double(s.feasible) / double(std::max<std::size_t>(1, s.orientations)));
    if (!s.any_feasible()) {
      out += fmt::format("{:<12} {:>9}  (no feasible orientation: {} infeasible, {} solver failures)\n", s.name, feas,
                         s.infeasible, s.failed);
      continue;
    }
    auto at = [&](std::size_t k) {
      return fmt::format("({:.1f}, {:.1f})", grid.points[k].roll_deg, grid.points[k].pitch_deg);
    };
    out += fmt::format("{:<12} {:>9}  {:>6.3f} {:>6.3f} {:>16}  {:>6.3f} {:>6.3f} {:>16}\n", s.name, feas, s.X1.min,
                       s.X1.max, at(s.X1.argmin), s.X2.min, s.X2.max, at(s.X2.argmin));
    if (s.infeasible || s.failed)
      out += fmt::format("{:<12} {} infeasible, {} solver failures\n", "", s.infeasible, s.failed);
  }
  return out;
}

}  // namespace momav::analysis
