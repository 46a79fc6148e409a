#pragma once
// The hover-limit options shared by `momav feasibility` and `momav faults`
// (docs/feasibility.md, docs/faults.md): mass (default: the file's mass_kg),
// per-motor max thrust, unidirectional fixed-tilt thrust, objective, grid,
// control margins, threads, JSON. One place for their names, help and checks.
#include <CLI/CLI.hpp>
#include <string>

#include "cli/common.hpp"
#include "cli/design_args.hpp"
#include "core/airframe.hpp"
#include "io/errors.hpp"

namespace momav::cli {

struct HoverLimitArgs {
  std::string grid = "paper";
  std::string objective = "least-squares";
  double mass = 0, max_thrust = 0;
  bool unidirectional = false;
  bool no_margins = false;
  int polygon_sides = 16;
  bool json = false;
  int threads = 0;
};

inline void add_hover_limit_options(CLI::App* c, HoverLimitArgs& a, bool max_thrust_required) {
  c->add_option("--mass", a.mass, "mass, kg (default: the file's mass_kg)");
  CLI::Option* mt = c->add_option("--max-thrust", a.max_thrust, "per-motor thrust limit, N");
  if (max_thrust_required) mt->required();
  c->add_flag("--unidirectional", a.unidirectional, "fixed-tilt propellers push only (thrust >= 0)");
  c->add_option("--grid", a.grid, "paper | paper:STEP_DEG | sphere:N")->capture_default_str();
  c->add_option("--objective", a.objective, "least-squares | minmax (the allocation whose X1/X2 are reported)")
      ->capture_default_str();
  c->add_option("--polygon-sides", a.polygon_sides,
                "attainable set: vertices sampled on each rotating arm's thrust disk (even, 4..64)")
      ->capture_default_str();
  c->add_flag("--no-margins", a.no_margins, "skip the control margins (attainable set)");
  c->add_flag("--json", a.json, "print the result as JSON on stdout");
  c->add_option("--threads", a.threads, "worker threads (0 = all cores)");
}

// --mass when given (positive), else the file's mass_kg; InputError otherwise.
inline double mass_from(const core::Airframe& af, double mass) {
  if (mass != 0) return require_positive(mass, "--mass");
  if (af.mass_kg) return *af.mass_kg;
  throw InputError(af.source_file, "--mass", "needed (the file has no mass_kg)");
}

}  // namespace momav::cli
