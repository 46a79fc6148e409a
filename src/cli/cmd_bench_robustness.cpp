// momav bench robustness: seeded simulated flights under realistic motion
// capture (noise, latency, dropped frames, an occlusion) at a grid of levels;
// faults and errors against the true state per level, and a figure of the
// error against the noise level (simulation/robustness_bench.hpp).
#include <map>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "simulation/robustness_bench.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "render/robustness_figure.hpp"

namespace momav::cli {
using namespace momav::flight;
using namespace momav::simulation;
namespace {

struct Args {
  int flights = 2, jobs = 2;
  std::vector<std::string> trajectories{"orientation-sweep", "position-sweep", "roll-revolutions"};
  std::string motor = "tmotor_f100_8331", allocator = "sqp", estimator = "polyfit", airframe = "momav";
  std::string out = "results", format = "png";
  unsigned seed = 1;
  bool json = false, no_figure = false;
};

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"mean", s.mean}, {"sigma", s.sigma}, {"p90", s.p90}, {"max", s.max}};
}

void run(const Args& a) {
  if (a.flights < 1) throw InputError("", "--flights", "must be at least 1");
  if (a.jobs < 1) throw InputError("", "--jobs", "must be at least 1");
  if (a.trajectories.empty()) throw InputError("", "--trajectory", "give at least one");
  for (const auto& t : a.trajectories) {
    const TrajectoryKind k = parse_trajectory_kind(t, "--trajectory");
    if (k == TrajectoryKind::Hold) throw InputError("", "--trajectory", "a paper trajectory, not hold");
  }
  const render::FigureFormat format = render::parse_figure_format(a.format);
  RobustnessSettings s;
  s.airframe = a.airframe;
  s.motor = a.motor;
  s.allocator = parse_allocator_kind(a.allocator, "--allocator");
  s.estimator = parse_estimator_kind(a.estimator, "--estimator");
  const std::vector<RobustnessLevel> grid = default_robustness_grid(a.trajectories);
  const auto w0 = std::chrono::steady_clock::now();
  const std::vector<RobustnessLevelResult> res = run_robustness_bench(grid, s, a.flights, a.seed, a.jobs);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const std::size_t n_jobs = grid.size() * std::size_t(a.flights);
  std::string figure;
  if (!a.no_figure) {
    if (!a.out.empty()) io::ensure_directory(a.out);
    figure = (std::filesystem::path(a.out) / ("bench-robustness" + std::string(render::extension(format)))).string();
    std::vector<render::RobustnessFigurePoint> points;
    for (const auto& r : res)
      points.push_back({r.level.trajectory, r.level.noise_position_mm, r.level.noise_orientation_deg, r.level.latency_ms,
                        r.level.drop_fraction, r.level.occlusion_ms, r.pos.mean, r.ori.mean});
    render::write_robustness_figure(points, figure, format);
  }
  int total_faults = 0;
  for (const auto& r : res) total_faults += r.faults;
  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : res) {
      j.push_back({{"level",
                    {{"trajectory", r.level.trajectory},
                     {"noise_position_mm", r.level.noise_position_mm},
                     {"noise_orientation_deg", r.level.noise_orientation_deg},
                     {"latency_ms", r.level.latency_ms},
                     {"drop_fraction", r.level.drop_fraction},
                     {"occlusion_ms", r.level.occlusion_ms},
                     {"mocap_rate_hz", s.mocap_rate_hz}}},
                   {"flights", r.flights},
                   {"faults", r.faults},
                   {"fault_kinds", r.fault_names},
                   {"outcomes", r.outcomes},
                   {"position_error_mm", stats_json(r.pos)},
                   {"orientation_error_deg", stats_json(r.ori)},
                   {"singularity_peaks", {{"count", r.peaks}, {"mean_peak_position_error_mm", r.peak_mm}}},
                   {"velocity_rms_error_m_s", r.velocity_rms},
                   {"angular_velocity_rms_error_deg_s", r.angular_velocity_rms},
                   {"allocator_fallbacks", r.fallbacks},
                   {"wrench_limited", r.limited},
                   {"wall_time_s", r.wall_s}});
    }
    print_json(j);
  } else {
    std::cout << fmt::format("{:<18} {:>5} {:>5} {:>5} {:>5} {:>4} | {:>3} {:>3} | {:>19} | {:>19} | {:>7} {:>7} | {:>4} {:>6}\n",
                             "trajectory", "mm", "deg", "ms", "drop", "occl", "n", "flt", "pos mm mean/p90/max",
                             "ori deg mean/p90/max", "v m/s", "w deg/s", "peak", "wall s");
    for (const auto& r : res)
      std::cout << fmt::format(
          "{:<18} {:>5.2f} {:>5.2f} {:>5.1f} {:>5.3f} {:>4.0f} | {:>3} {:>3} | {:>5.1f} {:>6.1f} {:>6.1f} | {:>5.2f} {:>6.2f} "
          "{:>6.2f} | {:>7.4f} {:>7.2f} | {:>4} {:>6.1f}\n",
          r.level.trajectory, r.level.noise_position_mm, r.level.noise_orientation_deg, r.level.latency_ms,
          r.level.drop_fraction, r.level.occlusion_ms, r.flights, r.faults, r.pos.mean, r.pos.p90, r.pos.max, r.ori.mean,
          r.ori.p90, r.ori.max, r.velocity_rms, r.angular_velocity_rms, r.peaks, r.wall_s);
    std::map<std::string, int> outcomes;
    for (const auto& r : res)
      for (const auto& [name, n] : r.outcomes) outcomes[name] += n;
    std::string counted;
    for (const auto& [name, n] : outcomes) counted += fmt::format("{}{} {}", counted.empty() ? "" : ", ", n, name);
    std::cout << fmt::format("{} flights ({}), {} faults, {:.1f} s wall time\n", n_jobs, counted, total_faults, wall);
    if (!figure.empty()) std::cout << "wrote " << figure << "\n";
  }
  std::fprintf(stderr, "momav bench robustness: %zu flights in %.1f s wall time%s%s\n", n_jobs, wall,
               figure.empty() ? "" : ", figure ", figure.c_str());
  int unsafe = 0;
  for (const auto& r : res)
    for (const auto& [name, n] : r.outcomes)
      if (name == "crashed" || name == "lost_control") unsafe += n;
  set_exit_status(unsafe > 0 ? 4 : total_faults == 0 ? kExitOk : kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "robustness", "seeded simulated flights under motion-capture noise, latency, drops and an occlusion");
  c->add_option("--flights", a->flights, "seeded flights per level")->capture_default_str();
  c->add_option("--trajectory", a->trajectories, "paper trajectories (one or more)")->capture_default_str();
  c->add_option("--motor", a->motor, "simulated motors: fitted motor model (configs/motors/NAME.yaml)")
      ->capture_default_str();
  c->add_option("--allocator", a->allocator, "sqp | pinv")->capture_default_str();
  c->add_option("--estimator", a->estimator, "polyfit | difference")->capture_default_str();
  c->add_option("--airframe", a->airframe, "airframe file")->capture_default_str();
  c->add_option("--seed", a->seed, "seed of the first flight of each level (flight k: seed + k)")->capture_default_str();
  c->add_option("--jobs", a->jobs, "flights run in parallel")->capture_default_str();
  c->add_option("--out", a->out, "directory of the figure bench-robustness.<format>")->capture_default_str();
  c->add_option("--format", a->format, "figure format png | svg | pdf")->capture_default_str();
  c->add_flag("--no-figure", a->no_figure, "do not draw the figure");
  c->add_flag("--json", a->json, "JSON array of the levels on stdout");
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
