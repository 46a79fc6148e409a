// momav bench efficiency: the paper's full sweep (ten configurations, X1 and
// X2, 2 degree grid), timed. Prints wall time and hover problems per second.
#include <chrono>
#include <fmt/format.h>
#include <iostream>

#include "analysis/efficiency.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "io/data_paths.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

const char* kPaperConfigurations[] = {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot",
                                      "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"};

struct Args {
  int repeat = 5;
  int threads = 0;
  std::string grid = "paper";
  bool json = false;
};

void run(const Args& a) {
  std::vector<Airframe> frames;
  for (const char* n : kPaperConfigurations) frames.push_back(load_airframe(io::resolve_data_file(n, "geometries", ".yaml")));
  const OrientationGrid grid = make_grid(a.grid);
  EfficiencyOptions opt;
  opt.progress = false;
  opt.threads = a.threads;
  std::vector<double> times;
  double checksum = 0;
  for (int r = 0; r < std::max(1, a.repeat); ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& f : frames) {
      const EfficiencySummary s = summarize(compute_efficiency(f, grid, opt));
      checksum += s.X1.min + s.X2.min;
    }
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  const double best = times.front(), median = times[times.size() / 2];
  const double problems = double(grid.points.size()) * double(frames.size());
  if (a.json) {
    print_json({{"configurations", frames.size()}, {"orientations_per_configuration", grid.points.size()},
                {"hover_problems", problems}, {"wall_time_s_best", best}, {"wall_time_s_median", median},
                {"problems_per_second", problems / best}, {"repeats", times.size()}});
    return;
  }
  std::cout << fmt::format(
      "paper sweep: {} configurations x {} orientations = {:.0f} hover problems (X1 and X2)\n"
      "wall time: best {:.3f} s, median {:.3f} s over {} runs; {:.3g} hover problems/s\n",
      frames.size(), grid.points.size(), problems, best, median, times.size(), problems / best);
  (void)checksum;
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("efficiency", "time the paper's full efficiency sweep (10 configurations, 2 deg grid)");
  c->add_option("--repeat", args->repeat, "runs (the best and the median are reported)")->capture_default_str();
  c->add_option("--threads", args->threads, "worker threads (0 = all cores)");
  c->add_option("--grid", args->grid, "grid (default: the paper's)")->capture_default_str();
  c->add_flag("--json", args->json, "JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
