// momav sitl [fly options]: software in the loop. Starts `momav world` and
// the unchanged `momav fly --bus /dev/i2c-8` (its Linux I2C calls pointed at
// the world by LD_PRELOAD=libmomav_i2c_world.so and MOMAV_I2C_WORLD), its
// pose from the world's NatNet stream and, with --remote-script, its
// transmitter on the world's pseudo-terminal; waits for both and prints one
// summary (docs/sitl.md).
#include <algorithm>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "flight/operator/remote_script.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::cli {
using namespace momav::flight;
namespace {

struct Args {
  std::string airframe = "momav", remote_script, log = "results/sitl-flight.csv", world_log = "results/sitl-world.csv";
  std::string firmware, mocap, arm_motor, motor;
  std::vector<std::string> absent, stalls;
  double duration = 0;
  int nice = -10;  // both processes' nice value (0: the caller's)
  bool json = false;
  std::vector<std::string> fly;  // everything else: passed to momav fly
};

int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

// Starts argv with its stdout to out_path; with nice != 0 at that nice value
// (threads created later inherit it); a refusal is said on stderr, the run goes on.
pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::string& out_path,
            int nice) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (nice != 0 && ::setpriority(PRIO_PROCESS, 0, nice) != 0)
      std::fprintf(stderr, "momav sitl: could not set nice %d for %s (%s): it runs at the caller's priority\n", nice,
                   argv.size() > 1 ? argv[1].c_str() : "?", std::strerror(errno));
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    const int fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, STDOUT_FILENO);
    std::vector<char*> v;
    for (const std::string& s : argv) v.push_back(const_cast<char*>(s.c_str()));
    v.push_back(nullptr);
    ::execv(v[0], v.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return nlohmann::json::parse(ss.str());
  } catch (const std::exception&) {
    return nullptr;
  }
}

void run(const Args& a) {
  namespace fs = std::filesystem;
  if (a.nice < -20 || a.nice > 19) throw InputError("", "--nice", "must be -20..19");
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string preload = (fs::path(self).parent_path() / "libmomav_i2c_world.so").string();
  if (!fs::exists(preload)) throw InputError(preload, "", "the preload library is missing (build target momav_i2c_world)");
  for (const std::string& f : a.fly)
    if (f == "--bus" || f == "--sim" || f == "--remote" || f == "--natnet-port" || f == "--natnet-group")
      throw InputError("", f, "set by momav sitl (the world's bus, NatNet stream and transmitter)");
  double duration = a.duration;
  if (!a.remote_script.empty() && !(duration > 0)) duration = load_remote_script(a.remote_script).end_s() + 1.0;
  const fs::path dir = fs::temp_directory_path() / fmt::format("momav_sitl_{}", ::getpid());
  fs::create_directories(dir);
  const std::string sock = (dir / "i2c.sock").string(), ready = (dir / "ready.json").string();
  const int port = free_udp_port();
  for (const std::string& p : {a.log, a.world_log})
    if (const auto parent = fs::path(p).parent_path(); !parent.empty()) fs::create_directories(parent);

  std::vector<std::string> w = {self, "world", "--i2c", sock, "--natnet", fmt::format("udp://127.0.0.1:{}", port),
                                "--ready-file", ready, "--airframe", a.airframe, "--log", a.world_log, "--json"};
  if (!a.remote_script.empty()) w.insert(w.end(), {"--remote-script", a.remote_script});
  if (duration > 0) w.insert(w.end(), {"--duration", fmt::format("{}", duration + 5.0)});
  if (!a.firmware.empty()) w.insert(w.end(), {"--firmware", a.firmware});
  if (!a.mocap.empty()) w.insert(w.end(), {"--mocap", a.mocap});
  if (!a.arm_motor.empty()) w.insert(w.end(), {"--arm-motor", a.arm_motor});
  if (!a.motor.empty()) w.insert(w.end(), {"--motor", a.motor});
  for (const std::string& s : a.absent) w.insert(w.end(), {"--absent", s});
  for (const std::string& s : a.stalls) w.insert(w.end(), {"--stall", s});
  const pid_t world = spawn(w, {}, (dir / "world.json").string(), a.nice);
  // The world is ready when it has written its ready file.
  std::string pty;
  const auto t0 = std::chrono::steady_clock::now();
  while (true) {
    if (fs::exists(ready)) {
      pty = read_json(ready).value("remote", "");
      break;
    }
    int st;
    if (::waitpid(world, &st, WNOHANG) == world) {
      fs::remove_all(dir);
      throw InputError("", "world", "momav world ended before it was ready (see its message above)");
    }
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(30)) {
      ::kill(world, SIGKILL);
      wait_exit(world);
      fs::remove_all(dir);
      throw InputError("", "world", "momav world not ready within 30 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::vector<std::string> f = {self, "fly", "--bus", "/dev/i2c-8", "--natnet-group", "", "--natnet-port",
                                std::to_string(port), "--airframe", a.airframe, "--log", a.log, "--json"};
  if (!pty.empty()) f.insert(f.end(), {"--remote", pty});
  if (duration > 0) f.insert(f.end(), {"--duration", fmt::format("{}", duration)});
  // The flight knows the motors the world flies (--motor), unless told otherwise (--flight-motor).
  if (!a.motor.empty() && std::find(a.fly.begin(), a.fly.end(), "--flight-motor") == a.fly.end())
    f.insert(f.end(), {"--flight-motor", a.motor});
  f.insert(f.end(), a.fly.begin(), a.fly.end());
  const pid_t fly = spawn(f, {"LD_PRELOAD=" + preload, "MOMAV_I2C_WORLD=" + sock}, (dir / "fly.json").string(), a.nice);
  // The flight's nice value once its child has set it (or given up).
  nlohmann::json nice_now = nullptr;
  for (int k = 0; k < 100; ++k) {
    errno = 0;
    const int n = ::getpriority(PRIO_PROCESS, fly);
    if (errno != 0) break;
    nice_now = n;
    if (n == a.nice || a.nice == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const int fly_exit = wait_exit(fly);
  ::kill(world, SIGTERM);
  const int world_exit = wait_exit(world);
  const nlohmann::json fj = read_json((dir / "fly.json").string()), wj = read_json((dir / "world.json").string());
  fs::remove_all(dir);
  nlohmann::json j = {{"fly_exit", fly_exit}, {"world_exit", world_exit}, {"flight", fj}, {"world", wj},
                      {"world_log", a.world_log}, {"flight_log", a.log}, {"nice_requested", a.nice},
                      {"nice", nice_now}};
  const bool ok = fly_exit == 0 && world_exit == 0;
  j["success"] = ok;
  if (a.json) {
    print_json(j);
  } else {
    std::cout << fmt::format("flight: exit {}, world: exit {}\n", fly_exit, world_exit);
    if (fj.is_object()) {
      std::string faults;
      for (const auto& x : fj.value("faults", nlohmann::json::array()))
        faults += x.value("fault", "") + ": " + x.value("message", "") + "; ";
      std::cout << fmt::format("flight outcome: armed {}, landed {}, faults: {}\n",
                               fj.value("armed_at_s", nlohmann::json(nullptr)).dump(), fj.value("landed", false),
                               faults.empty() ? "none" : faults);
      if (fj.contains("position_error_mm"))
        std::cout << fmt::format("position error mean {:.1f} mm, orientation error mean {:.2f} deg\n",
                                 fj["position_error_mm"].value("mean", 0.0), fj["orientation_error_deg"].value("mean", 0.0));
    }
    if (wj.is_object()) {
      std::cout << fmt::format("world: CPU share {:.1f} %, max lateness {:.1f} ms, touchdown up to {:.2f} m/s, {}\n",
                               100 * wj.value("cpu_share", 0.0), wj.value("max_lateness_ms", 0.0),
                               wj.value("max_touchdown_speed_m_s", 0.0), wj.value("intact", false) ? "intact" : "NOT intact");
      for (const auto& e : wj.value("events", nlohmann::json::array()))
        std::cout << fmt::format("  world {:8.3f} s  {}\n", e.value("t_s", 0.0), e.value("event", ""));
    }
    std::cout << "world log: " << a.world_log << ", flight log: " << a.log << "\n";
  }
  if (fly_exit == kExitBadInput) set_exit_status(kExitBadInput);
  else set_exit_status(ok ? kExitOk : kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("sitl", "software in the loop: momav world + the unchanged momav fly --bus "
                                              "(through libmomav_i2c_world.so); other options go to momav fly");
  c->allow_extras();
  c->fallthrough(false);  // unknown options are the flight's (momav fly), not the parent's
  c->add_option("--airframe", a->airframe, "airframe file (world and flight)")->capture_default_str();
  c->add_option("--remote-script", a->remote_script, "transmitter script for the world's SBUS pseudo-terminal");
  c->add_option("--duration", a->duration, "flight length, s (default: the script's end + 1 s)");
  c->add_option("--log", a->log, "the flight's CSV log")->capture_default_str();
  c->add_option("--world-log", a->world_log, "the world's CSV log (true state)")->capture_default_str();
  c->add_option("--firmware", a->firmware, "world: folder of the board objects");
  c->add_option("--mocap", a->mocap, "world: motion-capture file or 'ideal'");
  c->add_option("--arm-motor", a->arm_motor, "world: DC gear motor file of the arm servos");
  c->add_option("--motor", a->motor, "world: fitted motor file or 'linear' (default: the airframe's motor.model); the flight's "
                "--flight-motor too unless given");
  c->add_option("--absent", a->absent, "world: leave this board off the bus (repeatable)");
  c->add_option("--stall", a->stalls, "world: stall a board's loop, ADDR@T_S:MS (repeatable)");
  c->add_option("--nice", a->nice,
                 "nice value of world and flight (default -10: ahead of other work on this machine, as the drone's "
                 "flight computer runs the flight alone; 0: the caller's; raising needs the privilege)")
      ->capture_default_str();
  c->add_flag("--json", a->json, "print the summary as JSON on stdout");
  c->callback([a, c] {
    a->fly = c->remaining();
    run(*a);
  });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
