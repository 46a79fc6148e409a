#include "analysis/feasibility_report.hpp"

#include <cmath>

#include "core/hover_option_names.hpp"

namespace momav::analysis {
using namespace momav::core;

namespace {
nlohmann::json at(const OrientationGrid& g, std::size_t k) {
  return {{"roll_deg", g.points[k].roll_deg}, {"pitch_deg", g.points[k].pitch_deg}};
}
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json feasibility_summary_json(const Airframe& af, const OrientationGrid& grid, const FeasibilityOptions& opt,
                                        const FeasibilityMap& map, const FeasibilitySummary& s) {
  nlohmann::json infeasible = nlohmann::json::array(), failed = nlohmann::json::array();
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    if (map.points[k].status == HoverStatus::Infeasible) infeasible.push_back(at(grid, k));
    if (map.points[k].status == HoverStatus::SolverFailed) {
      nlohmann::json j = at(grid, k);
      j["message"] = map.points[k].message;
      failed.push_back(j);
    }
  }
  nlohmann::json j;
  j["name"] = af.name;
  j["file"] = af.source_file;
  j["grid"] = grid.spec;
  j["mass_kg"] = opt.mass_kg;
  j["weight_N"] = map.weight_N;
  j["max_thrust_N"] = opt.max_thrust_N;
  j["unidirectional"] = opt.unidirectional;
  j["objective"] = hover_objective_name(opt.objective);
  j["orientations"] = s.orientations;
  j["feasible"] = s.feasible;
  j["feasible_fraction"] = s.feasible_fraction;
  j["min_force_margin_N"] = opt.margins ? num(s.min_force_margin_N) : nlohmann::json(nullptr);
  j["min_torque_margin_Nm"] = opt.margins ? num(s.min_torque_margin_Nm) : nlohmann::json(nullptr);
  if (opt.margins && s.feasible) {
    j["min_force_margin_at"] = at(grid, s.argmin_force);
    j["min_torque_margin_at"] = at(grid, s.argmin_torque);
    j["force_margin_error_bound_N"] = s.force_margin_error_N;
    j["torque_margin_error_bound_Nm"] = s.torque_margin_error_Nm;
    j["attainable_set"] = {{"generators", map.hull_generators}, {"facets", map.hull_facets},
                           {"exact", map.hull_exact}, {"polygon_sides", opt.polygon_sides},
                           {"method", opt.cgal_hull ? "cgal" : "enumerate"}, {"shrink", map.hull_shrink}};
  }
  j["X2_min"] = s.feasible ? nlohmann::json(s.X2.min) : nlohmann::json(nullptr);
  j["infeasible"] = infeasible;
  j["failed"] = failed;
  j["ipopt_solves"] = map.ipopt_solves;
  return j;
}

}  // namespace momav::analysis
