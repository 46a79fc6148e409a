// momav bench design: the inner loop (worst case of one candidate, least
// squares and min-max), a 6-arm rotating search of 10^4 candidates, and the
// MPI speed-up of one search on 1 and 2 ranks (mpirun, one thread per rank).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <thread>
#include <unistd.h>

#include "analysis/worst_case_fast.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "design/design_search.hpp"
#include "io/data_paths.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args {
  long candidates = 10000;
  long mpi_candidates = 1000;
  int np = 2;
  bool skip_mpi = false;
  bool skip_search = false;
  bool json = false;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Mean ms per call over at least `min_calls` calls and 0.5 s.
template <class F>
double ms_per_call(F&& f, int min_calls) {
  const auto t0 = std::chrono::steady_clock::now();
  int n = 0;
  while (n < min_calls || seconds_since(t0) < 0.5) f(), ++n;
  return 1e3 * seconds_since(t0) / n;
}

std::string self_exe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("momav") : p.string();
}

// Runs a command, returns (wall s, stdout).
std::pair<double, std::string> run_timed(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    if (pclose(p) != 0) throw std::runtime_error("bench command failed: " + cmd);
  } else {
    throw std::runtime_error("cannot run: " + cmd);
  }
  return {seconds_since(t0), out};
}

double load_1min() {
  double l = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = -1;
    std::fclose(f);
  }
  return l;
}

double sum_of(const nlohmann::json& a) {
  double s = 0;
  for (const auto& x : a) s += x.get<double>();
  return s;
}
double max_of(const nlohmann::json& a) {
  double m = 0;
  for (const auto& x : a) m = std::max(m, x.get<double>());
  return m;
}

void run(const Args& a) {
  nlohmann::json j;
  // Other processes share the cores: the load average before and after tells
  // whether the wall times are the machine's or a share of it.
  j["machine"] = {{"cores", std::thread::hardware_concurrency()}, {"load_1min_before", load_1min()}};
  // 1. Inner loop on oct_rot (6 rotating arms).
  const Airframe oct = load_airframe(io::resolve_data_file("oct_rot", "geometries", ".yaml"));
  FastWorstCaseOptions ls, ls1, mm;
  ls1.metric = WorstMetric::X1;
  mm.objective = HoverObjective::MinMax;
  const double t_ls = ms_per_call([&] { fast_worst_case(oct, ls); }, 200);
  const double t_ls1 = ms_per_call([&] { fast_worst_case(oct, ls1); }, 20);
  const double t_mm = ms_per_call([&] { fast_worst_case(oct, mm); }, 5);
  j["inner_loop_ms"] = {{"least_squares_X2", t_ls}, {"least_squares_X1", t_ls1}, {"minmax_X2", t_mm}};
  if (!a.json)
    std::cout << fmt::format("worst case of one 6-arm rotating candidate (oct_rot): least-squares X2 {:.4f} ms, "
                             "X1 {:.3f} ms, min-max X2 {:.2f} ms\n",
                             t_ls, t_ls1, t_mm);
  const design::Ranks& ranks = design::Ranks::world();
  // 2. Searches of `candidates` candidates, all threads of this process.
  if (!a.skip_search) {
    for (HoverObjective obj : {HoverObjective::LeastSquares, HoverObjective::MinMax}) {
      design::DesignOptions o;
      o.arms = 6;
      o.objective = obj;
      o.evaluations = a.candidates;
      o.progress = false;
      const design::DesignResult r = design::run_design(o, ranks);
      const char* name = obj == HoverObjective::MinMax ? "minmax" : "least_squares";
      double cpu = 0;
      for (double c : r.rank_cpu_s) cpu += c;
      j["search"][name] = {{"candidates", r.evaluations}, {"wall_s", r.wall_s},   {"threads", r.threads},
                           {"best_X2", r.best.value},     {"cpu_s", cpu},         {"sample_s", r.sample_s},
                           {"local_s", r.local_s},        {"verify_s", r.verify_s}, {"verified", r.verified}};
      if (!a.json)
        std::cout << fmt::format("6-arm rotating search, {}: {} candidates in {:.2f} s on {} thread(s) ({:.1f} s CPU; "
                                 "phases {:.1f} / {:.1f} / {:.1f} s), best X2 {:.9f}\n",
                                 name, r.evaluations, r.wall_s, r.threads, cpu, r.sample_s, r.local_s, r.verify_s,
                                 r.best.value);
      if (obj == HoverObjective::MinMax && r.evaluations >= 10000)
        j["targets"]["search_10k_minmax_le_300s"] = r.wall_s <= 300.0;
    }
  }
  // 3. MPI speed-up: the same min-max search on 1 and np ranks, one thread each.
  if (!a.skip_mpi) {
    if (!design::mpi_available()) {
      j["mpi"] = "unavailable (built without MPI)";
      if (!a.json) std::cout << "MPI: unavailable (built without MPI)\n";
    } else {
      const std::string root = geteuid() == 0 ? " --allow-run-as-root" : "";
      const std::string tmp = (std::filesystem::temp_directory_path() / fmt::format("momav_bench_{}", getpid())).string();
      auto cmd = [&](int np) {
        return fmt::format("mpirun -np {}{} --oversubscribe '{}' -q design --arms 6 --objective minmax --evaluations {} "
                           "--threads 1 --no-figure --json --out '{}' 2>/dev/null",
                           np, root, self_exe(), a.mpi_candidates, tmp);
      };
      const auto [w1, o1] = run_timed(cmd(1));
      const auto [w2_s, o2] = run_timed(cmd(a.np));
      const auto j1 = nlohmann::json::parse(o1), j2 = nlohmann::json::parse(o2);
      const double s1 = j1["wall_s"].get<double>(), s2 = j2["wall_s"].get<double>();
      std::filesystem::remove_all(tmp);
      const bool same = j1["best"]["value"] == j2["best"]["value"] && j1["best"]["parameters"] == j2["best"]["parameters"] &&
                        j1["evaluations"] == j2["evaluations"];
      // From the ranks' own work (CPU time, not waits): what the split gives on idle cores.
      const auto& w2 = j2["timing"]["rank_work_s"];
      const double cpu1 = sum_of(j1["timing"]["rank_cpu_s"]), cpu2max = max_of(j2["timing"]["rank_cpu_s"]);
      const double balance = w2.empty() ? 0.0 : sum_of(w2) / double(w2.size()) / std::max(1e-12, max_of(w2));
      j["mpi"] = {{"candidates", a.mpi_candidates},
                  {"np", a.np},
                  {"search_s_1", s1},
                  {"search_s_np", s2},
                  {"speedup", s1 / s2},
                  {"process_s_1", w1},
                  {"process_s_np", w2_s},
                  {"process_speedup", w1 / w2_s},
                  {"same_result", same},
                  {"best_value", j1["best"]["value"]},
                  {"cpu_s_1", cpu1},
                  {"rank_cpu_s_np", j2["timing"]["rank_cpu_s"]},
                  {"rank_work_s_np", w2},
                  {"balance", balance},
                  {"cooperative_local", j2["timing"].value("cooperative_local", false)},
                  {"dynamic_ranks", j2["timing"].value("dynamic_ranks", false)},
                  {"cpu_speedup", cpu1 / std::max(1e-12, cpu2max)}};
      j["targets"]["mpi_speedup_ge_1_7"] = s1 / s2 >= 1.7;
      if (!a.json)
        std::cout << fmt::format(
            "MPI, 6-arm min-max search of {} candidates, 1 thread per rank: 1 rank {:.2f} s, {} ranks {:.2f} s "
            "(search), speed-up {:.2f}x; whole processes {:.2f} s / {:.2f} s ({:.2f}x); same result: {}\n"
            "  ranks' work: CPU {:.1f} s on 1 rank, at most {:.1f} s per rank on {} (CPU speed-up {:.2f}x), "
            "balance mean/max {:.3f}\n",
            a.mpi_candidates, s1, a.np, s2, s1 / s2, w1, w2_s, w1 / w2_s, same ? "yes" : "NO", cpu1, cpu2max, a.np,
            cpu1 / std::max(1e-12, cpu2max), balance);
    }
  }
  j["machine"]["load_1min_after"] = load_1min();
  if (!a.json)
    std::cout << fmt::format("load average (1 min) before / after: {:.2f} / {:.2f} on {} cores\n",
                             j["machine"]["load_1min_before"].get<double>(), j["machine"]["load_1min_after"].get<double>(),
                             std::thread::hardware_concurrency());
  if (a.json) print_json(j);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("design", "time the design search: inner loop, 10^4 candidates, MPI speed-up");
  c->add_option("--candidates", args->candidates, "candidates of the timed searches")->capture_default_str();
  c->add_option("--mpi-candidates", args->mpi_candidates, "candidates of the MPI comparison")->capture_default_str();
  c->add_option("--np", args->np, "ranks of the MPI comparison")->capture_default_str();
  c->add_flag("--skip-mpi", args->skip_mpi, "no MPI comparison");
  c->add_flag("--skip-search", args->skip_search, "no 10^4-candidate searches");
  c->add_flag("--json", args->json, "JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
