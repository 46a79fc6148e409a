#include "sizing/catalog_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <sstream>

#include "io/errors.hpp"
#include "sizing/sizing.hpp"

namespace momav::sizing {
using namespace momav::core;
namespace {

struct Group {
  std::vector<const MotorModel*> models;
  double v_min = 1e300, v_max = 0;
};

std::optional<double> throttle_at(const MotorModel& m, double T) {
  if (!m.thrust_in_range(T)) return std::nullopt;
  return m.throttle_for_thrust(T);
}

Candidate evaluate(const Airframe& af, const HoverEnvelope& env, const MotorModel& stand, const Group& g,
                   const Battery* battery, const CatalogSizingInput& in, double mean_per_weight,
                   std::size_t& below_range) {
  Candidate c;
  c.motor = stand.motor.empty() ? stand.name() : stand.motor;
  c.propeller = stand.propeller;
  c.model_name = stand.name();
  c.motor_file = stand.source_file;
  c.stand_voltage_V = stand.reference_voltage_V();
  c.voltage_V = battery ? battery->voltage_V() : stand.reference_voltage_V();
  c.takeoff_mass_kg = in.mass_kg + (battery && battery->mass_kg ? *battery->mass_kg : 0.0);
  if (battery) c.battery = battery->name;
  const double weight = c.takeoff_mass_kg * af.gravity_m_s2;
  c.hover_thrust_mean_N = mean_per_weight * weight;
  c.hover_thrust_worst_N = weight / (af.arm_count() * env.x2.min);
  if (battery && (c.voltage_V < g.v_min * (1 - in.voltage_extension) || c.voltage_V > g.v_max * (1 + in.voltage_extension))) {
    c.reason = fmt::format("battery {:.1f} V outside the measured {:.1f}..{:.1f} V (+-{:.0f} %): not extrapolated",
                           c.voltage_V, g.v_min, g.v_max, 100 * in.voltage_extension);
    return c;
  }
  SizingInput si;
  si.mass_kg = c.takeoff_mass_kg;
  si.margin = in.margin;
  if (battery) si.battery = *battery;
  si.other_power_W = in.other_power_W;
  si.failure_thrust_per_weight = in.failure_thrust_per_weight;
  si.failure_case = in.failure_case;
  SizingResult r;
  try {
    r = size_airframe(af, env, stand, si);
  } catch (const MotorRangeError& e) {
    c.reason = e.what();
    return c;
  }
  const MotorModel m = battery ? stand.at_voltage(c.voltage_V) : stand;
  c.model = m;
  c.required_max_thrust_N = r.required_max_thrust_N;
  c.max_thrust_N = r.motor_thrust_N.max;
  c.margin = c.max_thrust_N / c.hover_thrust_worst_N;
  c.hover_throttle_mean = throttle_at(m, c.hover_thrust_mean_N);
  c.hover_throttle_worst = throttle_at(m, c.hover_thrust_worst_N);
  if (m.thrust_in_range(c.hover_thrust_worst_N)) c.current_A = m.current(c.hover_thrust_worst_N);
  if (r.hover_power_W) {
    c.hover_power_W = r.hover_power_W->max;
    c.current_total_A = r.hover_power_W->max / c.voltage_V;
  }
  if (r.flight_time_min) c.flight_time_min = r.flight_time_min->min;
  c.feasible = r.motor_ok;
  if (!r.can_hover)
    c.reason = fmt::format("cannot hover at the worst orientation: {:.2f} N per motor needed, the fitted range ends at "
                           "{:.2f} N at {:.1f} V",
                           c.hover_thrust_worst_N, c.max_thrust_N, c.voltage_V);
  else if (!r.motor_ok && r.failure_hover_thrust_N && *r.failure_hover_thrust_N > in.margin * c.hover_thrust_worst_N)
    c.reason = fmt::format("with a motor out ({}) {:.2f} N per motor needed, the fitted range ends at {:.2f} N at {:.1f} V",
                           in.failure_case, *r.failure_hover_thrust_N, c.max_thrust_N, c.voltage_V);
  else if (!r.motor_ok)
    c.reason = fmt::format("margin {:.3f} < {:g}: the fitted range ends at {:.2f} N at {:.1f} V, worst hover {:.2f} N",
                           std::floor(c.margin * 1000) / 1000, in.margin, c.max_thrust_N, c.voltage_V,
                           c.hover_thrust_worst_N);
  if (c.feasible && r.motors_below_range > 0) ++below_range;
  return c;
}

}  // namespace

double mean_max_thrust_per_weight(const HoverEnvelope& env) {
  const std::size_t b = env.sphere_begin < env.thrust_per_weight.size() ? env.sphere_begin : 0;
  double s = 0;
  for (std::size_t k = b; k < env.thrust_per_weight.size(); ++k)
    s += *std::max_element(env.thrust_per_weight[k].begin(), env.thrust_per_weight[k].end());
  return env.thrust_per_weight.size() > b ? s / double(env.thrust_per_weight.size() - b) : 0;
}

CatalogRanking rank_catalog(const Airframe& af, const HoverEnvelope& env, const std::vector<MotorModel>& catalog,
                            const CatalogSizingInput& in) {
  if (!(in.mass_kg > 0)) throw InputError("", "CatalogSizingInput.mass_kg", "must be > 0");
  if (catalog.empty()) throw InputError("", "catalog", "no motor models");
  CatalogRanking out;
  const double mean = mean_max_thrust_per_weight(env);
  // Motor and propeller groups with their measured voltages.
  std::map<std::pair<std::string, std::string>, Group> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const MotorModel& m : catalog) {
    const auto id = std::make_pair(m.motor.empty() ? m.name() : m.motor, m.propeller);
    if (!groups.count(id)) order.push_back(id);
    Group& g = groups[id];
    g.models.push_back(&m);
    std::vector<double> v = m.voltage_dependence().measured_V;
    v.push_back(m.reference_voltage_V());
    for (double x : v) g.v_min = std::min(g.v_min, x), g.v_max = std::max(g.v_max, x);
  }
  bool warned_mass = false;
  for (const Battery& b : in.batteries)
    if (!b.mass_kg && !warned_mass) {
      out.warnings.push_back(fmt::format("battery {} has no mass_kg: the take-off mass is --mass alone", b.name));
      warned_mass = true;
    }
  std::size_t below_range = 0;
  for (const auto& id : order) {
    const Group& g = groups[id];
    if (in.batteries.empty()) {
      for (const MotorModel* m : g.models)
        out.candidates.push_back(evaluate(af, env, *m, g, nullptr, in, mean, below_range));
      continue;
    }
    for (const Battery& b : in.batteries) {
      const MotorModel* nearest = g.models.front();
      for (const MotorModel* m : g.models)
        if (std::abs(std::log(m->reference_voltage_V() / b.voltage_V())) <
            std::abs(std::log(nearest->reference_voltage_V() / b.voltage_V())))
          nearest = m;
      out.candidates.push_back(evaluate(af, env, *nearest, g, &b, in, mean, below_range));
    }
  }
  if (below_range > 0)
    out.warnings.push_back(fmt::format("{} feasible candidates have motors that hover below the fitted thrust range at "
                                       "some orientation: their power there is interpolated linearly to 0 W at 0 N",
                                       below_range));
  const bool by_time = !in.batteries.empty();
  std::stable_sort(out.candidates.begin(), out.candidates.end(), [by_time](const Candidate& a, const Candidate& b) {
    if (a.feasible != b.feasible) return a.feasible;
    if (a.feasible) {
      if (by_time) return a.flight_time_min.value_or(0) > b.flight_time_min.value_or(0);
      return a.hover_power_W.value_or(1e300) < b.hover_power_W.value_or(1e300);
    }
    return a.margin > b.margin;
  });
  if (!out.candidates.empty() && out.candidates.front().feasible) out.chosen = 0;
  return out;
}

namespace {
nlohmann::json opt_json(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json ranking_json(const CatalogRanking& r, const Airframe& af, const HoverEnvelope& env,
                            const CatalogSizingInput& in) {
  nlohmann::json list = nlohmann::json::array();
  for (const Candidate& c : r.candidates)
    list.push_back({{"motor", c.motor},
                    {"propeller", c.propeller},
                    {"voltage_V", c.voltage_V},
                    {"feasible", c.feasible},
                    {"reason", c.reason},
                    {"hover_throttle_worst", opt_json(c.hover_throttle_worst)},
                    {"margin", c.margin},
                    {"current_A", opt_json(c.current_A)},
                    {"flight_time_min", opt_json(c.flight_time_min)},
                    {"battery", c.battery.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.battery)},
                    {"model", c.model_name},
                    {"motor_file", c.motor_file},
                    {"stand_voltage_V", c.stand_voltage_V},
                    {"takeoff_mass_kg", c.takeoff_mass_kg},
                    {"hover_thrust_mean_N", c.hover_thrust_mean_N},
                    {"hover_thrust_worst_N", c.hover_thrust_worst_N},
                    {"hover_throttle_mean", opt_json(c.hover_throttle_mean)},
                    {"required_max_thrust_N", c.required_max_thrust_N},
                    {"max_thrust_N", c.max_thrust_N},
                    {"current_total_A", opt_json(c.current_total_A)},
                    {"hover_power_W", opt_json(c.hover_power_W)}});
  nlohmann::json bats = nlohmann::json::array();
  for (const Battery& b : in.batteries)
    bats.push_back({{"name", b.name},
                    {"file", b.source_file},
                    {"voltage_V", b.voltage_V()},
                    {"capacity_mAh", b.capacity_mAh * b.packs_parallel},
                    {"usable_energy_Wh", b.usable_energy_Wh()},
                    {"mass_kg", opt_json(b.mass_kg)}});
  std::size_t feasible = 0;
  for (const Candidate& c : r.candidates) feasible += c.feasible;
  return {{"airframe", af.name},
          {"motors", af.arm_count()},
          {"mass_kg", in.mass_kg},
          {"margin_required", in.margin},
          {"survive_failures", in.failure_thrust_per_weight ? 1 : 0},
          {"failure_case", in.failure_case},
          {"x2", {{"min", env.x2.min}, {"max", env.x2.max}}},
          {"x2_source", env.x2.source},
          {"hover_thrust_per_weight", {{"mean", mean_max_thrust_per_weight(env)}, {"worst", 1.0 / (af.arm_count() * env.x2.min)}}},
          {"batteries", bats},
          {"ranked_by", in.batteries.empty() ? "hover_power_W" : "flight_time_min"},
          {"feasible", feasible},
          {"chosen", r.chosen ? nlohmann::json(*r.chosen) : nlohmann::json(nullptr)},
          {"candidates", list},
          {"warnings", r.warnings}};
}

std::string ranking_table(const CatalogRanking& r, const Airframe& af, const HoverEnvelope& env,
                          const CatalogSizingInput& in, std::size_t max_rows) {
  std::ostringstream o;
  std::size_t feasible = 0;
  for (const Candidate& c : r.candidates) feasible += c.feasible;
  o << fmt::format("airframe {} ({} motors), {:.3f} kg without battery; X2 {:.3f} (worst) .. {:.3f}; hover thrust per "
                   "motor {:.4f} (mean) .. {:.4f} (worst) x weight\n",
                   af.name, af.arm_count(), in.mass_kg, env.x2.min, env.x2.max, mean_max_thrust_per_weight(env),
                   1.0 / (af.arm_count() * env.x2.min));
  o << fmt::format("required: max thrust >= {:.2f} x worst hover thrust{}; {} candidates, {} feasible; ranked by {}\n",
                   in.margin, in.failure_thrust_per_weight ? ", and the worst single motor failure (" + in.failure_case + ")" : "",
                   r.candidates.size(), feasible, in.batteries.empty() ? "hover power" : "flight time (worst orientation)");
  o << fmt::format("{:>3} {:<28} {:<26} {:<24} {:>5} {:>6} {:>11} {:>11} {:>6} {:>7} {:>7} {:>7} {:>7} {}\n", "#",
                   "motor", "propeller", "battery", "V", "kg", "T_mean/wst", "u_mean/wst", "margin", "I_mot_A",
                   "I_tot_A", "P_W", "t_min", "status");
  auto num = [](const std::optional<double>& x, const char* f) {
    return x ? fmt::format(fmt::runtime(f), *x) : std::string("-");
  };
  std::size_t rows = 0;
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    const Candidate& c = r.candidates[k];
    if (max_rows && rows >= max_rows) {
      o << fmt::format("... {} more (--top 0 shows all)\n", r.candidates.size() - k);
      break;
    }
    ++rows;
    o << fmt::format("{:>3} {:<28.28} {:<26.26} {:<24.24} {:>5.1f} {:>6.3f} {:>5.2f}/{:<5.2f} {:>5}/{:<5} {:>6.2f} {:>7} "
                     "{:>7} {:>7} {:>7} {}\n",
                     k + 1, c.motor, c.propeller.empty() ? "-" : c.propeller, c.battery.empty() ? "-" : c.battery,
                     c.voltage_V, c.takeoff_mass_kg, c.hover_thrust_mean_N, c.hover_thrust_worst_N,
                     num(c.hover_throttle_mean, "{:.2f}"), num(c.hover_throttle_worst, "{:.2f}"), c.margin,
                     num(c.current_A, "{:.2f}"), num(c.current_total_A, "{:.1f}"), num(c.hover_power_W, "{:.0f}"),
                     num(c.flight_time_min, "{:.1f}"),
                     c.feasible ? (r.chosen && *r.chosen == k ? "CHOSEN" : "ok") : "REJECTED: " + c.reason);
  }
  if (!r.chosen) o << "no candidate meets the requirement\n";
  return o.str();
}

}  // namespace momav::sizing
