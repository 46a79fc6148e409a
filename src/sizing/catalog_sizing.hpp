#pragma once
// Sizing from a motor catalog (momav size --catalog, docs/sizing.md): every
// motor/propeller model of the catalog, with every battery, is checked like
// `momav size` checks one motor (sizing.hpp: the airframe's exact worst-case
// hover thrust per motor, margin, single failures) and the candidates are
// ranked by flight time among those that meet the margin.
//
// Per candidate (motor and propeller, battery):
//  * voltage: the battery's (cells x nominal cell voltage); the catalog model
//    of that motor and propeller measured nearest to it is scaled to it with
//    its voltage dependence (fitted when the catalog has several voltages).
//    A battery further than `voltage_extension` outside the measured voltages
//    is rejected (not extrapolated). Without batteries every model is a
//    candidate at its own voltage, ranked by hover power.
//  * take-off mass = mass without battery + the battery's mass_kg.
//  * hover thrust per motor: mean = mean over the sphere orientations of the
//    largest motor thrust; worst = m g / (N X2_min) (exact worst case).
//  * margin = top of the fitted thrust range at that voltage / worst hover
//    thrust; feasible when >= the required margin (and, with a failure
//    requirement, the top reaches the worst single failure's thrust).
//  * current per motor at the worst orientation; total = worst hover power /
//    voltage; flight time = usable energy / worst hover power (conservative).
// Sorted: feasible by flight time (longest first; by hover power without
// batteries), then the rejected by margin (largest first).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/airframe.hpp"
#include "sizing/battery.hpp"
#include "sizing/hover_envelope.hpp"
#include "sizing/motor_model.hpp"

namespace momav::sizing {

struct CatalogSizingInput {
  double mass_kg = 0;  // take-off mass without the battery
  double margin = 1.5;
  std::optional<double> failure_thrust_per_weight;  // --survive-failures 1 (failure_sizing.hpp)
  std::string failure_case;
  std::vector<Battery> batteries;
  double other_power_W = 0;
  double voltage_extension = 0.15;  // accepted fraction outside the measured voltages
};

struct Candidate {
  std::string motor, propeller, model_name, motor_file, battery;
  double voltage_V = 0, stand_voltage_V = 0, takeoff_mass_kg = 0;
  bool feasible = false;
  std::string reason;  // why not feasible ("" when feasible)
  double hover_thrust_mean_N = 0, hover_thrust_worst_N = 0, required_max_thrust_N = 0, max_thrust_N = 0, margin = 0;
  std::optional<double> hover_throttle_mean, hover_throttle_worst;
  std::optional<double> current_A, current_total_A;  // per motor / from the battery, worst orientation
  std::optional<double> hover_power_W;               // worst orientation (incl. other_power_W)
  std::optional<double> flight_time_min;
  std::optional<MotorModel> model;  // at voltage_V (for the figure)
};

struct CatalogRanking {
  std::vector<Candidate> candidates;  // sorted (header comment)
  std::optional<std::size_t> chosen;  // index of the best feasible one
  std::vector<std::string> warnings;
};

CatalogRanking rank_catalog(const core::Airframe& af, const HoverEnvelope& env, const std::vector<MotorModel>& catalog,
                            const CatalogSizingInput& in);

// Mean over the sphere orientations of the largest motor thrust, in units of the weight.
double mean_max_thrust_per_weight(const HoverEnvelope& env);

nlohmann::json ranking_json(const CatalogRanking& r, const core::Airframe& af, const HoverEnvelope& env,
                            const CatalogSizingInput& in);
std::string ranking_table(const CatalogRanking& r, const core::Airframe& af, const HoverEnvelope& env,
                          const CatalogSizingInput& in, std::size_t max_rows = 0);

}  // namespace momav::sizing
