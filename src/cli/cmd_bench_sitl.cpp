// momav bench sitl: software in the loop in real time. Runs `momav sitl`
// (the world with the four boards' firmware, the unchanged flight command
// through libmomav_i2c_world.so) on a scripted hover, then reports the
// world's CPU share and lateness (did it keep real time?) and the flight
// loop's compute time per tick (its log's compute_us: the tick's own work,
// the eight I2C round trips through the world's socket included) and tick
// interval, against the loop's period; and how long those round trips took
// (timed by libmomav_i2c_world.so with MOMAV_I2C_WORLD_TIMES; a tick's
// transfers are one burst, the next tick's come ~4 ms later).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "io/errors.hpp"

namespace momav::cli {
namespace {

struct Args {
  double duration = 8, stick = 0.8, rate = 250;
  int nice = -10;
  bool json = false;
  std::string keep;  // folder to keep the logs in ("" = a temporary one, removed)
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

// The flight log's armed rows: tick times and compute times.
void read_flight_log(const std::string& path, std::vector<double>& t_s, std::vector<double>& compute_us) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("the flight log " + path + " is missing or empty");
  std::vector<std::string> cols;
  std::stringstream h(line);
  for (std::string f; std::getline(h, f, ',');) cols.push_back(f);
  auto col = [&](const std::string& n) {
    const auto it = std::find(cols.begin(), cols.end(), n);
    if (it == cols.end()) throw std::runtime_error("the flight log has no column " + n);
    return std::size_t(it - cols.begin());
  };
  const std::size_t ct = col("t_s"), cs = col("state"), cc = col("compute_us");
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() <= std::max({ct, cs, cc}) || f[cs] != "armed") continue;
    t_s.push_back(std::atof(f[ct].c_str()));
    compute_us.push_back(std::atof(f[cc].c_str()));
  }
}

void run(const Args& a) {
  namespace fs = std::filesystem;
  if (!(a.duration >= 4 && a.duration <= 120)) throw InputError("", "--duration", "must be 4..120 s");
  if (!(a.stick > 0.5 && a.stick <= 1)) throw InputError("", "--stick", "must be in (0.5, 1] (a climb)");
  require_positive(a.rate, "--rate");
  const fs::path dir = a.keep.empty() ? fs::temp_directory_path() / fmt::format("momav_bench_sitl_{}", ::getpid())
                                      : fs::path(a.keep);
  fs::create_directories(dir);
  // Arm at 1 s, z stick up at 2 s (take-off, hover), down and disarmed at the end.
  const double end = a.duration;
  std::ofstream s(dir / "hover.csv");
  s << "t_s";
  for (int k = 0; k < 16; ++k) s << ",ch" << k;
  s << ",link\n";
  const double rows[][3] = {{0, 0, 0}, {1, 0, 1}, {2, a.stick, 1}, {end - 0.5, a.stick, 1}, {end, 0, 1}};
  for (const auto& r : rows) {
    s << r[0];
    for (int k = 0; k < 16; ++k) s << "," << (k == 0 ? r[1] : k == 9 ? r[2] : 0.5);
    s << ",1\n";
  }
  s.close();
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string out = (dir / "sitl.json").string(), flog = (dir / "flight.csv").string();
  std::vector<std::string> argv = {self, "sitl", "--remote-script", (dir / "hover.csv").string(), "--log", flog,
                                   "--world-log", (dir / "world.csv").string(), "--nice", std::to_string(a.nice),
                                   fmt::format("--rate={}", a.rate), "--json"};
  std::fprintf(stderr, "momav bench sitl: flying %.0f s in real time (world + flight)...\n", a.duration);
  const pid_t pid = ::fork();
  const std::string times = (dir / "i2c_times.txt").string();
  if (pid == 0) {
    ::setenv("MOMAV_I2C_WORLD_TIMES", times.c_str(), 1);
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, STDERR_FILENO);
    std::vector<char*> v;
    for (const std::string& x : argv) v.push_back(const_cast<char*>(x.c_str()));
    v.push_back(nullptr);
    ::execv(v[0], v.data());
    ::_exit(127);
  }
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  std::ifstream jin(out);
  std::stringstream js;
  js << jin.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(js.str(), nullptr, false);
  if (!j.is_object() || !j["world"].is_object()) {
    if (a.keep.empty()) fs::remove_all(dir);
    throw std::runtime_error("momav sitl gave no summary (exit " + std::to_string(WEXITSTATUS(st)) + ")");
  }
  std::vector<double> t, us, dt;
  read_flight_log(flog, t, us);
  for (std::size_t k = 1; k < t.size(); ++k) dt.push_back(1e6 * (t[k] - t[k - 1]));
  // The transfers' round trips, and their sum per burst (a gap over 1 ms starts the next tick's).
  std::vector<double> rtt_us, burst_us;
  {
    std::ifstream tin(times);
    long long start = 0, dur = 0, prev_end = -1;
    while (tin >> start >> dur) {
      rtt_us.push_back(1e-3 * double(dur));
      if (prev_end < 0 || start - prev_end > 1000000) burst_us.push_back(0);
      burst_us.back() += 1e-3 * double(dur);
      prev_end = start + dur;
    }
  }
  if (a.keep.empty()) fs::remove_all(dir);
  if (us.size() < 10) throw std::runtime_error("the flight did not arm (fewer than 10 armed ticks)");
  const nlohmann::json& w = j["world"];
  const double period_us = 1e6 / a.rate;
  const double p50 = quantile(us, 0.5), p99 = quantile(us, 0.99), mx = *std::max_element(us.begin(), us.end());
  const double cpu = w.value("cpu_share", 0.0), late_frac = w.value("late_steps_fraction", 1.0);
  // Real time: fewer than 1 % of the 1 ms steps more than 1 ms late.
  const bool real_time = late_frac < 0.01;
  const bool tick_ok = p99 < 0.1 * period_us;
  const bool flown = j.value("fly_exit", -1) == 0 && j.value("world_exit", -1) == 0;
  const nlohmann::json r = {
      {"duration_s", a.duration},
      {"rate_hz", a.rate},
      {"period_us", period_us},
      {"nice", j.value("nice", nlohmann::json(nullptr))},
      {"flight", {{"armed_ticks", us.size()},
                  {"compute_us", {{"p50", p50}, {"p99", p99}, {"max", mx}}},
                  {"tick_interval_us", {{"p50", quantile(dt, 0.5)}, {"p99", quantile(dt, 0.99)},
                                        {"max", dt.empty() ? 0.0 : *std::max_element(dt.begin(), dt.end())}}},
                  {"p99_fraction_of_period", p99 / period_us},
                  {"exit", j.value("fly_exit", -1)}}},
      {"i2c", {{"transfers_timed", rtt_us.size()},
               {"round_trip_us", {{"p50", quantile(rtt_us, 0.5)}, {"p99", quantile(rtt_us, 0.99)},
                                  {"max", rtt_us.empty() ? 0.0 : *std::max_element(rtt_us.begin(), rtt_us.end())}}},
               {"per_tick_us", {{"p50", quantile(burst_us, 0.5)}, {"p99", quantile(burst_us, 0.99)},
                                {"max", burst_us.empty() ? 0.0 : *std::max_element(burst_us.begin(), burst_us.end())}}}}},
      {"world", {{"cpu_share", cpu},
                 {"max_lateness_ms", w.value("max_lateness_ms", 0.0)},
                 {"late_steps_fraction", late_frac},
                 {"i2c_transfers", w.value("i2c_transfers", 0)},
                 {"i2c_lock_wait_us", w.value("i2c_lock_wait_us", nlohmann::json(nullptr))},
                 {"exit", j.value("world_exit", -1)}}},
      {"real_time", real_time},
      {"tick_p99_within_10pct", tick_ok},
      {"pass", real_time && tick_ok && flown}};
  if (a.json) {
    print_json(r);
  } else {
    std::cout << fmt::format("world: CPU share {:.1f} % of one core (the four boards' firmware included), "
                             "{:.2f} % of 1 ms steps late by > 1 ms, max lateness {:.1f} ms -> {}\n",
                             100 * cpu, 100 * late_frac, w.value("max_lateness_ms", 0.0),
                             real_time ? "real time" : "NOT real time")
              << fmt::format("flight: {} armed ticks at {:g} Hz; compute per tick p50 {:.0f} us, p99 {:.0f} us, max "
                             "{:.0f} us; tick interval p99 {:.0f} us, max {:.0f} us\n",
                             us.size(), a.rate, p50, p99, mx, quantile(dt, 0.99),
                             dt.empty() ? 0.0 : *std::max_element(dt.begin(), dt.end()))
              << fmt::format("I2C through the world's socket: {} transfers, round trip p50 {:.0f} us, p99 {:.0f} us; "
                             "per tick p50 {:.0f} us, p99 {:.0f} us, max {:.0f} us\n",
                             rtt_us.size(), quantile(rtt_us, 0.5), quantile(rtt_us, 0.99), quantile(burst_us, 0.5),
                             quantile(burst_us, 0.99),
                             burst_us.empty() ? 0.0 : *std::max_element(burst_us.begin(), burst_us.end()))
              << fmt::format("tick p99 = {:.1f} % of the {:.0f} us period -> {}; flight exit {}, world exit {}\n",
                             100 * p99 / period_us, period_us, tick_ok ? "PASS (< 10 %)" : "FAIL (>= 10 %)",
                             j.value("fly_exit", -1), j.value("world_exit", -1));
  }
  set_exit_status(r["pass"].get<bool>() ? kExitOk : kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "sitl", "software in the loop in real time: the world's CPU share and the flight loop's tick time (momav sitl)");
  c->add_option("--duration", a->duration, "seconds of flight (arm at 1 s, hover from 2 s), 4..120")
      ->capture_default_str();
  c->add_option("--stick", a->stick, "z stick of the hover (0.5: hold height)")->capture_default_str();
  c->add_option("--rate", a->rate, "flight loop rate, Hz")->capture_default_str();
  c->add_option("--nice", a->nice, "nice value of world and flight (as momav sitl --nice)")->capture_default_str();
  c->add_option("--keep", a->keep, "keep the script and logs in this folder");
  c->add_flag("--json", a->json, "JSON on stdout");
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
