// momav size: motor, slip-ring and battery sizing for an airframe (docs/sizing.md).
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/progress.hpp"
#include "render/sizing_figure.hpp"
#include "sizing/catalog_sizing.hpp"
#include "sizing/failure_sizing.hpp"
#include "sizing/motor_catalog.hpp"
#include "sizing/hover_envelope.hpp"
#include "sizing/motor_model.hpp"
#include "sizing/sizing.hpp"
#include "sizing/sizing_report.hpp"

namespace momav::cli {
using namespace momav::core;
namespace {

struct Args {
  std::string geometry, motor, catalog, plot, slipring = "none";
  std::vector<std::string> batteries;
  std::size_t top = 0;
  double mass = 0, margin = 1.5, rating = 0, slipring_eff = 0, other_power = 0;
  int sphere = 2000;
  int survive_failures = 0;
  bool json = false;
};

// The figure of a catalog ranking: thrust against power per motor at each candidate's voltage.
void write_figure(const std::string& path, const sizing::CatalogRanking& r, const Airframe& af) {
  render::SizingFigure f;
  for (const auto& c : r.candidates) {
    if (!c.model) continue;
    render::ThrustPowerCurve curve;
    curve.label = fmt::format("{}{}{} at {:.1f} V{}", c.motor, c.propeller.empty() ? "" : " + ", c.propeller,
                              c.voltage_V, c.battery.empty() ? "" : " (" + c.battery + ")");
    curve.feasible = c.feasible;
    const sizing::Interval t = c.model->thrust_range();
    for (int k = 0; k <= 40; ++k) {
      const double T = t.min + (t.max - t.min) * k / 40.0;
      curve.thrust_N.push_back(T);
      curve.power_W.push_back(c.model->power(T));
    }
    if (r.chosen && &c == &r.candidates[*r.chosen]) {
      f.chosen = f.curves.size();
      f.band_min_N = c.hover_thrust_mean_N;
      f.band_max_N = c.hover_thrust_worst_N;
      if (c.model->thrust_in_range(c.hover_thrust_worst_N)) {
        f.chosen_thrust_N = c.hover_thrust_worst_N;
        f.chosen_power_W = c.model->power(c.hover_thrust_worst_N);
      }
      f.chosen_label = fmt::format("worst-orientation hover: {:.2f} N, {:.1f} W per motor{}", f.chosen_thrust_N,
                                   f.chosen_power_W,
                                   c.flight_time_min ? fmt::format(", {:.1f} min", *c.flight_time_min) : "");
      f.band_label = fmt::format("hover band at {:.3f} kg: {:.2f} N (mean orientation) .. {:.2f} N (worst)",
                                 c.takeoff_mass_kg, f.band_min_N, f.band_max_N);
    }
    f.curves.push_back(std::move(curve));
  }
  if (!r.chosen && !r.candidates.empty()) {
    const auto& c = r.candidates.front();
    f.band_min_N = c.hover_thrust_mean_N;
    f.band_max_N = c.hover_thrust_worst_N;
    f.band_label = fmt::format("hover band at {:.3f} kg: {:.2f} .. {:.2f} N (no candidate feasible)", c.takeoff_mass_kg,
                               f.band_min_N, f.band_max_N);
  }
  f.title = fmt::format("{}: thrust vs electrical power per motor of {} candidates (motor, propeller, battery voltage)",
                        af.name, f.curves.size());
  render::write_sizing_figure(path, f);
}

void run_catalog(const Args& a, const Airframe& af, double mass_kg, const sizing::EnvelopeOptions& eo) {
  if (!a.motor.empty()) throw InputError("", "--catalog", "give --motor or --catalog, not both");
  if (a.slipring != "none") throw InputError("", "--slipring", "not supported with --catalog (catalog models have no rings)");
  if (a.other_power < 0 || !std::isfinite(a.other_power)) throw InputError("", "--other-power", "must be >= 0");
  sizing::CatalogSizingInput in;
  in.mass_kg = mass_kg;
  in.margin = a.margin;
  in.other_power_W = a.other_power;
  for (const auto& b : a.batteries)
    in.batteries.push_back(sizing::load_battery(io::resolve_data_file(b, "configs/batteries", ".yaml")));
  const std::vector<sizing::MotorModel> catalog = sizing::load_motor_catalog(a.catalog);
  if (a.survive_failures == 1) {
    const sizing::FailureThrust ft = sizing::worst_single_failure_thrust(af);
    in.failure_thrust_per_weight = ft.thrust_per_weight;
    in.failure_case =
        ft.worst_case + fmt::format(" (roll {:.0f} pitch {:.0f} deg, {} grid)", ft.roll_deg, ft.pitch_deg, ft.grid);
  }
  const sizing::HoverEnvelope env = sizing::hover_envelope(af, eo);
  const sizing::CatalogRanking r = sizing::rank_catalog(af, env, catalog, in);
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (!a.plot.empty()) write_figure(a.plot, r, af);
  if (a.json) print_json(sizing::ranking_json(r, af, env, in));
  else {
    std::cout << sizing::ranking_table(r, af, env, in, a.top);
    if (!a.plot.empty()) std::cout << "figure written to " << a.plot << "\n";
  }
  if (!r.chosen) set_exit_status(kExitAnswerNo);
}

void run(const Args& a) {
  const Airframe af = load_airframe(io::resolve_data_file(a.geometry, "geometries", ".yaml"));
  if (a.motor.empty() == a.catalog.empty())
    throw InputError("", "--motor/--catalog", "give one motor file (--motor) or a catalog folder (--catalog)");
  if (!a.catalog.empty()) {
    double mass = 0;
    if (a.mass != 0) mass = require_positive(a.mass, "--mass");
    else throw InputError("", "--mass", "missing: give the take-off mass without the battery");
    if (!std::isfinite(a.margin) || a.margin < 1) throw InputError("", "--margin", "must be a number >= 1");
    if (a.sphere < 0 || a.sphere > 1000000) throw InputError("", "--sphere", "must be in 0..1000000");
    if (a.survive_failures != 0 && a.survive_failures != 1)
      throw InputError("", "--survive-failures", "must be 0 or 1 (single motor failures)");
    sizing::EnvelopeOptions eo;
    eo.sphere_points = a.sphere;
    eo.progress = false;
    run_catalog(a, af, mass, eo);
    return;
  }
  if (a.batteries.size() > 1)
    throw InputError("", "--battery", "several batteries are ranked with --catalog; with --motor give one");
  if (!a.plot.empty()) throw InputError("", "--plot", "the sizing figure needs --catalog");
  const sizing::MotorModel motor = sizing::load_motor_model(io::resolve_data_file(a.motor, "configs/motors", ".yaml"));
  sizing::SizingInput in;
  if (a.mass != 0) in.mass_kg = require_positive(a.mass, "--mass");
  else if (af.mass_kg) in.mass_kg = *af.mass_kg;
  else throw InputError(af.source_file, "mass_kg", "missing: give --mass");
  if (!std::isfinite(a.margin) || a.margin < 1) throw InputError("", "--margin", "must be a number >= 1");
  in.margin = a.margin;
  in.slipring = sizing::parse_slipring_placement(a.slipring);
  if (a.rating != 0) in.slipring_rating_A = require_positive(a.rating, "--slipring-rating");
  if (a.slipring_eff != 0) {
    in.slipring_efficiency = require_positive(a.slipring_eff, "--slipring-efficiency");
    if (*in.slipring_efficiency > 1) throw InputError("", "--slipring-efficiency", "must be <= 1");
  }
  if (!std::isfinite(a.other_power) || a.other_power < 0) throw InputError("", "--other-power", "must be >= 0");
  in.other_power_W = a.other_power;
  if (!a.batteries.empty())
    in.battery = sizing::load_battery(io::resolve_data_file(a.batteries.front(), "configs/batteries", ".yaml"));
  if (a.sphere < 0 || a.sphere > 1000000) throw InputError("", "--sphere", "must be in 0..1000000");
  sizing::EnvelopeOptions eo;
  eo.sphere_points = a.sphere;
  if (a.survive_failures != 0 && a.survive_failures != 1)
    throw InputError("", "--survive-failures", "must be 0 or 1 (single motor failures)");
  if (a.survive_failures == 1) {
    const sizing::FailureThrust ft = sizing::worst_single_failure_thrust(af);
    in.failure_thrust_per_weight = ft.thrust_per_weight;
    in.failure_case = ft.worst_case + fmt::format(" (roll {:.0f} pitch {:.0f} deg, {} grid)", ft.roll_deg, ft.pitch_deg, ft.grid);
  }
  const sizing::HoverEnvelope env = sizing::hover_envelope(af, eo);
  const sizing::SizingResult r = sizing::size_airframe(af, env, motor, in);
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (a.json) print_json(sizing::sizing_json(r, in));
  else std::cout << sizing::sizing_text(r, in);
  if (!r.motor_ok) set_exit_status(kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("size", "size motors, slip rings and battery: hover thrust, throttle, currents, flight time");
  c->add_option("--geometry,--airframe", args->geometry, "airframe file or name in geometries/")->required();
  c->footer(
      "One motor: --motor M [--battery B]. A catalog: --catalog DIR (momav motor catalog) [--battery B...]: every\n"
      "motor/propeller with every battery (the catalog model measured nearest the battery's voltage, scaled to it)\n"
      "is checked against the exact worst-case hover thrust per motor and ranked by flight time among those\n"
      "meeting --margin (and --survive-failures 1); --mass is then the mass without battery (each battery's\n"
      "mass_kg is added). Exit 3 when nothing qualifies. docs/sizing.md.");
  c->add_option("--mass", args->mass,
                "take-off mass, kg (default: the airframe's mass_kg); with --catalog: without the battery");
  c->add_option("--motor", args->motor, "motor file or name in configs/motors/ (momav motor fit)");
  c->add_option("--catalog", args->catalog, "catalog folder of motor files (momav motor catalog): rank them all");
  c->add_option("--battery", args->batteries,
                "battery file(s) or name(s) in configs/batteries/ (voltage, flight time; several with --catalog)");
  c->add_option("--plot", args->plot, "with --catalog: thrust vs electrical power figure (.png, .svg, .pdf)");
  c->add_option("--top", args->top, "with --catalog: table rows to print (0 = all)")->capture_default_str();
  c->add_option("--slipring", args->slipring, "none | after-esc | before-esc")->capture_default_str();
  c->add_option("--margin", args->margin, "required max thrust / worst-case hover thrust per motor")->capture_default_str();
  c->add_option("--slipring-rating", args->rating, "rated current of one slip ring, A (warn when exceeded)");
  c->add_option("--slipring-efficiency", args->slipring_eff,
                "relative thrust efficiency with the rings (default: from the motor file)");
  c->add_option("--other-power", args->other_power, "other loads on the battery (avionics, servos), W");
  c->add_option("--sphere", args->sphere, "extra sphere orientations for the X2 extremes (besides the paper grid)")
      ->capture_default_str();
  c->add_option("--survive-failures", args->survive_failures,
                "1: the motor must also carry the worst single motor failure (momav faults)")
      ->capture_default_str();
  c->add_flag("--json", args->json, "print the result as JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
