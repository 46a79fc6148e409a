// momav validate GEOMETRY: does the flight allocator reach the analysis optimum?
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "core/orientation_grid.hpp"
#include "flight/allocation/validate_allocator.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::flight;
namespace {

struct Args {
  std::string geometry;
  std::string grid = "paper";
  std::string start = "previous";
  std::string variant = "";
  std::string csv;
  double dt = 1.0;
  double tol = 1e-3;
  double force_tol = 0.01;
  bool json = false;
  bool quiet = false;
};

nlohmann::json where(const ValidateRun& r, int idx) {
  if (idx < 0) return nullptr;
  const Orientation& o = r.points[idx].orientation;
  return {{"roll_deg", o.roll_deg}, {"pitch_deg", o.pitch_deg}, {"yaw_deg", o.yaw_deg}};
}

void fill_run(nlohmann::json& j, const ValidateRun& r) {
  j["orientations"] = r.orientations;
  j["mismatches"] = r.mismatches;
  j["max_abs_dX1"] = r.max_abs_dX1;
  j["max_abs_dX1_at"] = where(r, r.at_dX1);
  j["max_abs_dX2"] = r.max_abs_dX2;
  j["max_abs_dX2_at"] = where(r, r.at_dX2);
  j["max_force_error_N"] = r.max_force_error_N;
  j["max_force_error_at"] = where(r, r.at_force);
  j["mean_abs_dX1"] = r.mean_abs_dX1;
  j["mean_abs_dX2"] = r.mean_abs_dX2;
  j["not_settled"] = r.not_settled;
  j["fallbacks"] = r.fallbacks;
  j["wound_arms"] = r.wound;
  nlohmann::json list = nlohmann::json::array();
  for (const ValidatePoint& p : r.points) {
    if (!p.mismatch || list.size() >= 20) continue;
    list.push_back({{"roll_deg", p.orientation.roll_deg},
                    {"pitch_deg", p.orientation.pitch_deg},
                    {"yaw_deg", p.orientation.yaw_deg},
                    {"reason", p.reason}});
  }
  j["mismatch_examples"] = list;
}

std::string describe(const ValidateRun& r, int idx) {
  if (idx < 0) return "-";
  const Orientation& o = r.points[idx].orientation;
  return fmt::format("roll {:g}, pitch {:g}, yaw {:g} deg", o.roll_deg, o.pitch_deg, o.yaw_deg);
}

void print_run(const ValidateRun& r, const char* title) {
  std::cout << title << "\n";
  std::cout << fmt::format("  orientations {}, mismatches {} (not settled {}, fallbacks {}, wound arms {})\n",
                           r.orientations, r.mismatches, r.not_settled, r.fallbacks, r.wound);
  std::cout << fmt::format("  max |dX1| {:.3e} at {}\n", r.max_abs_dX1, describe(r, r.at_dX1));
  std::cout << fmt::format("  max |dX2| {:.3e} at {}\n", r.max_abs_dX2, describe(r, r.at_dX2));
  std::cout << fmt::format("  max force error {:.3e} N at {}\n", r.max_force_error_N, describe(r, r.at_force));
  std::cout << fmt::format("  mean |dX1| {:.3e}, mean |dX2| {:.3e}\n", r.mean_abs_dX1, r.mean_abs_dX2);
  int shown = 0;
  for (const ValidatePoint& p : r.points) {
    if (!p.mismatch || shown >= 5) continue;
    ++shown;
    std::cout << fmt::format("  mismatch at roll {:g}, pitch {:g}: {}\n", p.orientation.roll_deg,
                             p.orientation.pitch_deg, p.reason);
  }
}

void run(const Args& a) {
  const std::string path = io::resolve_data_file(a.geometry, "geometries", ".yaml");
  const AirframeFile file = read_airframe_file(path);
  const Airframe& af = file.airframe;
  AllocatorSettings settings = allocator_settings(file);
  if (!a.variant.empty()) settings.variant = parse_sqp_variant(a.variant, "--variant");
  const OrientationGrid grid = make_grid(a.grid);
  ValidateOptions opt;
  opt.dt_s = require_positive(a.dt, "--dt");
  opt.force_tol_N = require_positive(a.force_tol, "--force-tol");
  require_positive(a.tol, "--tol");
  if (a.start == "previous") opt.start = ValidateStart::Previous;
  else if (a.start == "pinv") opt.start = ValidateStart::Pinv;
  else throw InputError("", "--start", "expected previous or pinv, got '" + a.start + "'");
  opt.progress = !a.quiet;
  if (!a.csv.empty()) {
    const std::filesystem::path dir = std::filesystem::path(a.csv).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir))
      throw InputError("", "--csv", "directory '" + dir.string() + "' does not exist");
  }
  io::install_interrupt_handler();

  AllocatorSettings matched = settings;
  matched.lower_band_penalty = false;
  const ValidateRun ra = validate_allocator(af, matched, grid, opt, "matched");
  const ValidateRun rb = validate_allocator(af, settings, grid, opt, "as_configured");
  if (!a.csv.empty()) {
    write_validate_csv(ra, a.csv + ".matched.csv");
    write_validate_csv(rb, a.csv + ".as_configured.csv");
  }
  const bool pass = ra.mismatches == 0 && ra.max_abs_dX1 <= a.tol && ra.max_abs_dX2 <= a.tol;
  if (a.json) {
    nlohmann::json j;
    j["geometry"] = af.source_file;
    j["grid"] = grid.spec;
    j["variant"] = to_string(settings.variant);
    j["dt_s"] = a.dt;
    j["start"] = a.start;
    j["tolerance"] = a.tol;
    j["pass"] = pass;
    fill_run(j, ra);  // run (a) at the top level
    nlohmann::json b;
    fill_run(b, rb);
    b["upl"] = settings.upl;
    b["upw"] = settings.upw;
    j["as_configured"] = b;
    print_json(j);
  } else {
    std::cout << fmt::format("{} ({}), grid {}, SQP variant {}, dt {:g} s, start {}\n", af.name, af.source_file,
                             grid.spec, to_string(settings.variant), a.dt, a.start);
    print_run(ra, "(a) lower throttle-band penalty off (the analysis problem): must match");
    print_run(rb, fmt::format("(b) as configured (band {:g}..{:g}, weight {:g}): departs on purpose", settings.upl,
                              settings.uph, settings.upw)
                      .c_str());
    std::cout << (pass ? "PASS" : "FAIL") << fmt::format(": run (a) within {:g} in X1 and X2 with no mismatches\n", a.tol);
  }
  if (!pass) set_exit_status(kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("validate", "does the SQP flight allocator reach the hover optimum of the analysis?");
  c->add_option("geometry,--airframe", args->geometry, "airframe file with rotating arms and motor constants")->required();
  c->add_option("--grid", args->grid, "paper | paper:STEP_DEG | sphere:N")->capture_default_str();
  c->add_option("--start", args->start, "previous (warm start from the neighbouring orientation) | pinv")
      ->capture_default_str();
  c->add_option("--variant", args->variant, "SQP variant: paper | guarded (default: the file's, else guarded)");
  c->add_option("--dt", args->dt,
                 "loop period of the repeated solves, s (the steady state does not depend on it; the arm-velocity "
                 "weight aw/dt^2 sets how fast it is reached)")
      ->capture_default_str();
  c->add_option("--tol", args->tol, "pass threshold on |dX1| and |dX2| of run (a)")->capture_default_str();
  c->add_option("--force-tol", args->force_tol, "per-motor force difference counted as a mismatch, N")
      ->capture_default_str();
  c->add_option("--csv", args->csv, "write per-orientation results to PREFIX.matched.csv and PREFIX.as_configured.csv");
  c->add_flag("--json", args->json, "print the result as JSON on stdout");
  c->add_flag("--quiet", args->quiet, "no progress on stderr");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
