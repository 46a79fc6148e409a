// momav bench robustness: seeded simulated flights under realistic motion
// capture (noise, latency, dropped frames, an occlusion) at a grid of levels;
// faults and errors against the true state per level, and a figure of the
// error against the noise level (flight/robustness_bench.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <mutex>
#include <thread>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "flight/robustness_bench.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/worker_threads.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"
#include "render/figure_canvas.hpp"
#include "render/line_plot.hpp"

namespace momav::cli {
namespace {

struct Args {
  int flights = 2, jobs = 2;
  std::vector<std::string> trajectories{"orientation-sweep", "position-sweep", "roll-revolutions"};
  std::string motor = "tmotor_f100_8331", allocator = "sqp", estimator = "polyfit", airframe = "momav";
  std::string out = "results", format = "png";
  unsigned seed = 1;
  bool json = false, no_figure = false;
};

struct LevelResult {
  RobustnessLevel level;
  int flights = 0, faults = 0;
  std::vector<std::string> fault_names;
  ErrorStats pos, ori;
  double velocity_rms = 0, angular_velocity_rms = 0;
  int peaks = 0;
  double peak_mm = 0;
  long fallbacks = 0, limited = 0;
  double wall_s = 0;
};

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"mean", s.mean}, {"sigma", s.sigma}, {"p90", s.p90}, {"max", s.max}};
}

void write_figure(const std::vector<LevelResult>& res, const std::string& path, render::FigureFormat f) {
  // Error against the noise level, one line per trajectory and latency (no drops, no occlusion).
  const std::vector<std::pair<double, double>> noise = {{0, 0}, {0.2, 0.1}, {0.5, 0.2}, {1.0, 0.3}};
  std::vector<std::string> trajectories;
  for (const auto& r : res)
    if (std::find(trajectories.begin(), trajectories.end(), r.level.trajectory) == trajectories.end())
      trajectories.push_back(r.level.trajectory);
  const render::Rgb colors[3] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17}};
  const int W = 1100, H = 470;
  render::FigureCanvas canvas(path, f, W, H);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  render::set_font(cr, 15, true);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  render::draw_text(cr, "Flight error against motion-capture noise (mean over seeded flights, vs the true state)", W / 2.0,
                    20, render::Align::Center);
  for (int panel = 0; panel < 2; ++panel) {
    render::Panel p;
    p.left = 80 + panel * 530;
    p.top = 70;
    p.width = 440;
    p.height = 320;
    p.title = panel == 0 ? "Mean position error" : "Mean orientation error";
    p.y_label = panel == 0 ? "mm" : "deg";
    p.x_label = "noise sigma per axis: position mm / orientation deg";
    p.x_min = -0.3;
    p.x_max = 3.3;
    p.y_min = 0;
    for (const auto& n : noise) p.x_tick_labels.push_back(fmt::format("{:g} / {:g}", n.first, n.second));
    double ymax = 0;
    for (std::size_t ti = 0; ti < trajectories.size(); ++ti)
      for (double lat : {4.0, 8.0, 12.0}) {
        render::Series s;
        s.label = fmt::format("{} {:g} ms", trajectories[ti], lat);
        s.color = colors[ti % 3];
        s.dashed = lat == 8.0;
        s.markers = true;
        s.width = lat == 12.0 ? 2.2 : 1.2;
        for (std::size_t k = 0; k < noise.size(); ++k)
          for (const auto& r : res)
            if (r.level.trajectory == trajectories[ti] && r.level.latency_ms == lat && r.level.drop_fraction == 0 &&
                r.level.occlusion_ms == 0 && r.level.noise_position_mm == noise[k].first &&
                r.level.noise_orientation_deg == noise[k].second) {
              s.x.push_back(double(k));
              s.y.push_back(panel == 0 ? r.pos.mean : r.ori.mean);
              ymax = std::max(ymax, s.y.back());
            }
        if (!s.x.empty()) p.series.push_back(s);
      }
    p.y_max = std::max(1e-3, 1.35 * ymax);
    render::draw_panel(cr, p);
  }
  canvas.commit();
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
  // One job per (level, flight), handed out to the workers.
  const std::size_t n_jobs = grid.size() * std::size_t(a.flights);
  std::vector<RobustnessOutcome> outcomes(n_jobs);
  std::atomic<std::size_t> next{0};
  std::mutex err_mutex;
  std::string error;
  io::Progress progress("bench robustness: flights", n_jobs);
  auto worker = [&] {
    for (;;) {
      if (io::interrupted()) return;
      const std::size_t j = next.fetch_add(1);
      if (j >= n_jobs) return;
      try {
        outcomes[j] = fly_robustness(grid[j / a.flights], s, a.seed + unsigned(j % a.flights));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(err_mutex);
        if (error.empty()) error = e.what();
        next = n_jobs;
        return;
      }
      progress.advance();
    }
  };
  const auto w0 = std::chrono::steady_clock::now();
  io::run_workers(std::min<int>(a.jobs, int(n_jobs)), worker);
  io::throw_if_interrupted();
  if (!error.empty()) throw InputError(error);
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();

  std::vector<LevelResult> res;
  for (std::size_t L = 0; L < grid.size(); ++L) {
    LevelResult r;
    r.level = grid[L];
    std::vector<double> pe, oe;
    double vse = 0, wse = 0;
    long vn = 0;
    double peak_sum = 0;
    for (int k = 0; k < a.flights; ++k) {
      const RobustnessOutcome& o = outcomes[L * a.flights + k];
      ++r.flights;
      if (o.fault) {
        ++r.faults;
        r.fault_names.push_back(o.fault_name);
      }
      pe.insert(pe.end(), o.position_error_mm.begin(), o.position_error_mm.end());
      oe.insert(oe.end(), o.orientation_error_deg.begin(), o.orientation_error_deg.end());
      vse += o.velocity_se;
      wse += o.angular_velocity_se;
      vn += o.velocity_samples;
      r.peaks += o.peaks.count;
      peak_sum += o.peaks.mean_peak_mm * o.peaks.count;
      r.fallbacks += o.fallbacks;
      r.limited += o.limited;
      r.wall_s += o.wall_s;
    }
    r.pos = error_stats(pe);
    r.ori = error_stats(oe);
    if (vn) {
      r.velocity_rms = std::sqrt(vse / vn);
      r.angular_velocity_rms = std::sqrt(wse / vn) * 180 / M_PI;
    }
    if (r.peaks) r.peak_mm = peak_sum / r.peaks;
    res.push_back(r);
  }
  std::string figure;
  if (!a.no_figure) {
    if (!a.out.empty()) io::ensure_directory(a.out);
    figure = (std::filesystem::path(a.out) / ("bench-robustness" + std::string(render::extension(format)))).string();
    write_figure(res, figure, format);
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
    std::cout << fmt::format("{} flights, {} faults, {:.1f} s wall time\n", n_jobs, total_faults, wall);
    if (!figure.empty()) std::cout << "wrote " << figure << "\n";
  }
  std::fprintf(stderr, "momav bench robustness: %zu flights in %.1f s wall time%s%s\n", n_jobs, wall,
               figure.empty() ? "" : ", figure ", figure.c_str());
  set_exit_status(total_faults == 0 ? kExitOk : kExitAnswerNo);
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
