#include "world/world.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "firmware_host/firmware_plant.hpp"
#include "flight/pose_input/natnet_frame.hpp"
#include "flight/operator/remote_config.hpp"
#include "flight/pose_input/udp_socket.hpp"
#include "hardware/hardware_config.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "plant/mocap_model.hpp"
#include "simulation/sim_mocap_pose_source.hpp"
#include "world/i2c_socket_server.hpp"
#include "world/sbus_pty.hpp"

namespace momav::world {
using namespace momav::core;
using namespace momav::flight;

void parse_udp_url(const std::string& url, const std::string& flag, std::string& host, int& port) {
  const std::string pre = "udp://";
  const std::size_t colon = url.rfind(':');
  if (url.compare(0, pre.size(), pre) != 0 || colon == std::string::npos || colon < pre.size() + 1)
    throw InputError("", flag, "expected udp://HOST:PORT, got '" + url + "'");
  host = url.substr(pre.size(), colon - pre.size());
  char* end = nullptr;
  const long p = std::strtol(url.c_str() + colon + 1, &end, 10);
  if (*end || p < 1 || p > 65535) throw InputError("", flag, "port must be 1..65535 in '" + url + "'");
  port = int(p);
}

namespace {
double cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

nlohmann::json run_world(const WorldOptions& o, void (*ready)(const std::string&, void*), void* ctx) {
  if (o.i2c_path.empty()) throw InputError("", "WorldOptions.i2c_path", "required (the local socket the boards answer on)");
  if (!(o.duration_s >= 0) || !std::isfinite(o.duration_s)) throw InputError("", "WorldOptions.duration_s", "must be >= 0");
  if (!(o.speed > 0) || !std::isfinite(o.speed)) throw InputError("", "WorldOptions.speed", "must be > 0");
  const std::string af_path = io::resolve_data_file(o.airframe, "geometries", ".yaml");
  const Airframe af = load_airframe(af_path);
  const hw::HardwareConfig hwc = hw::load_hardware_config(io::resolve_data_file(o.hardware, "configs/hardware", ".yaml"));

  plant::PlantOptions po;
  po.physics_step_s = 0.001;
  const std::string motor = o.motor == "linear" ? "" : !o.motor.empty() ? o.motor : af.motor.model;
  if (!motor.empty()) po.motor_file = io::resolve_data_file(motor, "configs/motors", ".yaml");
  po.ground = plant::load_ground_contact(af_path);
  if (!po.ground) throw InputError(af_path, "ground_contact", "missing (the world starts on the ground)");
  po.initial.position_m.setZero();
  po.initial.orientation = Eigen::Quaterniond::Identity();

  fw::FirmwareRigOptions ro;
  ro.firmware_dir = o.firmware_dir.empty() ? fw::default_firmware_object_dir() : o.firmware_dir;
  ro.arm_motor = fw::load_dc_gear_motor(io::resolve_data_file(o.arm_motor, "configs/arm", ".yaml"));
  auto board_index = [&](int addr) {
    if (addr == hwc.motor_address) return 0;
    for (int k = 0; k < hw::kArmControllers; ++k)
      if (addr == hwc.arm_controllers[k].address) return k + 1;
    throw InputError("", "WorldOptions.absent/stalls", fmt::format("0x{:02x} is not a board of the hardware file", addr));
  };
  for (int a : o.absent) ro.present[std::size_t(board_index(a))] = false;
  if (ro.firmware_dir.empty())
    throw InputError("", "WorldOptions.firmware_dir", "this build has no board firmware (configure with -DMOMAV_FIRMWARE_DIR)");
  fw::FirmwarePlant plant(af, hwc, po, ro);

  plant::MocapOptions mo;
  if (o.mocap != "ideal") mo = plant::load_mocap_file(io::resolve_data_file(o.mocap, "configs/mocap", ".yaml"));
  if (mo.occlusion_start_s < 0) mo.occlusion_s = 0;  // an occlusion only where the mocap file puts one
  plant::validate(mo, o.mocap);
  plant::MocapModel mocap(mo);
  UdpSender natnet(o.natnet_host, o.natnet_port);
  natnet::Frame frame{};
  frame.rigid_body_count = 1;
  frame.rigid_bodies[0].id = 1;
  const natnet::Version version{4, 1};
  std::vector<std::uint8_t> packet(4096);

  std::mutex mu;
  I2cSocketServer server(o.i2c_path, plant.bus(), mu, [&plant] { return plant.time_s(); });

  RemoteScript script;
  std::unique_ptr<SbusPty> pty;
  if (!o.remote_script.empty()) {
    script = load_remote_script(o.remote_script);
    const RemoteConfig rc = load_remote_config(io::resolve_data_file(o.remote_config, "configs/remote", ".yaml"));
    pty = std::make_unique<SbusPty>(script, rc.raw_min, rc.raw_max);
  }
  if (ready) ready(pty ? pty->slave_path() : std::string(), ctx);

  std::ostringstream log;
  log << "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,vz_m_s,battery_V,legs_in_contact";
  for (int s = 0; s < 6; ++s) log << ",esc" << s << "_throttle";
  for (int i = 0; i < 6; ++i) log << ",arm" << i << "_rad";
  log << ",esc_frames,last_write_0x09_s\n";

  nlohmann::json events = nlohmann::json::array();
  auto event = [&](double t, const std::string& text) {
    events.push_back({{"t_s", t}, {"event", text}});
    std::fprintf(stderr, "momav world: %.3f s: %s\n", t, text.c_str());
  };
  std::vector<BoardStall> stalls = o.stalls;
  std::vector<bool> stall_done(stalls.size(), false);
  std::deque<plant::MocapFrame> in_flight;
  long sent = 0, dropped = 0;
  unsigned long frames_seen = 0;
  double last_frame_s = -1, max_late_s = 0, min_z = 1e9, max_z = -1e9, late_steps = 0;
  bool esc_stop_reported = true;
  int ground_events = 0;
  double max_touchdown = 0;
  long steps = 0;
  const double wall_limit = o.duration_s > 0 ? o.duration_s : 1e18;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_s();
  double t = 0, next_log = 0, script_t0 = -1;
  long clients_seen = 0;
  while (!io::interrupted() && t < wall_limit - 1e-9) {
    plant::RigidBodyState st;
    double last_write = -1;
    unsigned long frames_now = 0;
    server.yield_to_transfers();
    {
      std::lock_guard<std::mutex> lock(mu);
      for (std::size_t k = 0; k < stalls.size(); ++k)
        if (!stall_done[k] && plant.time_s() >= stalls[k].at_s) {
          stall_done[k] = true;
          plant.rig().stall_board(board_index(stalls[k].address), stalls[k].duration_s);
          event(plant.time_s(), fmt::format("board 0x{:02x}: loop stalled for {:.0f} ms", stalls[k].address,
                                            1e3 * stalls[k].duration_s));
        }
      plant.advance(0.001);
      t = plant.time_s();
      st = plant.state();
      last_write = server.last_write_s(hwc.motor_address);
      for (int s = 0; s < 6; ++s) frames_now += plant.rig().firmware_esc_frames(s);
    }
    ++steps;
    // The motor board's failsafe, seen from outside: when did its ESC frames stop?
    if (frames_now != frames_seen) {
      frames_seen = frames_now;
      last_frame_s = t;
      esc_stop_reported = false;
    } else if (!esc_stop_reported && t - last_frame_s > 0.02) {
      esc_stop_reported = true;
      if (last_write >= 0)
        event(last_frame_s, fmt::format("ESC frames stopped: last at {:.4f} s, {:.1f} ms after the last throttle "
                                        "write to 0x{:02x} ({:.4f} s); height {:.2f} m",
                                        last_frame_s, 1e3 * (last_frame_s - last_write), hwc.motor_address, last_write,
                                        st.position_m.z()));
    }
    min_z = std::min(min_z, st.position_m.z());
    max_z = std::max(max_z, st.position_m.z());
    if (const plant::GroundContact* g = plant.ground())
      for (; ground_events < g->events(); ++ground_events) {
        const plant::ContactEvent& e = g->event(ground_events);
        if (e.touchdown) {
          max_touchdown = std::max(max_touchdown, -e.vertical_speed_m_s);
          if (-e.vertical_speed_m_s > 1.0)
            event(e.t_s, fmt::format("hard touchdown at {:.2f} m/s", -e.vertical_speed_m_s));
        }
      }
    // Motion capture: exposures up to now, datagrams when they arrive.
    while (mocap.next_exposure_s() <= t) {
      const plant::MocapFrame f = mocap.capture(st.position_m, st.orientation);
      if (f.dropped)
        ++dropped;
      else
        in_flight.push_back(f);
    }
    while (!in_flight.empty() && in_flight.front().arrival_s <= t) {
      const plant::MocapFrame& f = in_flight.front();
      simulation::fill_natnet_frame(f, frame);
      const int n = natnet::encode_frame(frame, version, packet.data(), int(packet.size()));
      if (n > 0 && natnet.send(packet.data(), n)) ++sent;
      in_flight.pop_front();
    }
    // The transmitter script's clock starts when the flight command connects
    // (as an operator starts once the flight software is up), and again from
    // its first row when a restarted flight command connects (the operator
    // starts over: switch down, then up); until then its first row.
    if (const long c = server.clients(); c > clients_seen) {
      clients_seen = c;
      script_t0 = t;
      if (pty) {
        pty->restart();
        event(t, c == 1 ? "flight connected: remote script started"
                        : fmt::format("flight connected ({} connections so far): remote script restarted", c));
      }
    }
    if (pty) pty->advance(t, script_t0 < 0 ? 0.0 : t - script_t0);
    if (t >= next_log - 1e-9) {
      next_log += 0.01;
      const Eigen::Vector3d e = euler_zyx(st.orientation.toRotationMatrix()) * 180.0 / M_PI;
      log << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.2f},{:.3f},{:.2f},{}", t, st.position_m.x(),
                         st.position_m.y(), st.position_m.z(), e[0], e[1], e[2], st.velocity_m_s.z(),
                         plant.battery_voltage_V(), plant.ground() ? plant.ground()->legs_in_contact() : 0);
      for (int s = 0; s < 6; ++s) log << fmt::format(",{:.4f}", plant.rig().esc(s).throttle());
      for (int i = 0; i < 6; ++i) log << fmt::format(",{:.4f}", plant.arm_angle_rad(i));
      log << fmt::format(",{},{:.4f}\n", frames_now, last_write);
    }
    // Real time: sleep until the wall clock reaches the simulation time.
    const auto target = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(t / o.speed));
    const auto now = std::chrono::steady_clock::now();
    if (now < target) {
      std::this_thread::sleep_until(target);
    } else {
      const double late = std::chrono::duration<double>(now - target).count();
      max_late_s = std::max(max_late_s, late);
      if (late > 0.001) ++late_steps;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = cpu_s() - cpu0;
  if (!o.log.empty()) {
    io::write_file_atomic(o.log, log.str());
  }
  nlohmann::json j;
  j["sim_time_s"] = t;
  j["wall_time_s"] = wall;
  j["cpu_share"] = wall > 0 ? cpu / wall : 0.0;
  j["max_lateness_ms"] = 1e3 * max_late_s;
  j["late_steps_fraction"] = steps ? late_steps / double(steps) : 0.0;
  j["i2c_transfers"] = server.transfers();
  {
    std::lock_guard<std::mutex> lock(mu);
    j["i2c_lock_wait_us"] = {{"p50", 1e6 * server.lock_wait_quantile_s(0.5)},
                             {"p99", 1e6 * server.lock_wait_quantile_s(0.99)},
                             {"max", 1e6 * server.max_lock_wait_s()}};
  }
  j["i2c_clients"] = server.clients();
  j["natnet_frames_sent"] = sent;
  j["natnet_frames_dropped"] = dropped;
  j["sbus_frames"] = pty ? pty->frames() : 0;
  j["min_z_m"] = min_z;
  j["max_z_m"] = max_z;
  j["max_touchdown_speed_m_s"] = max_touchdown;
  j["events"] = events;
  if (!o.log.empty()) j["log"] = o.log;
  j["interrupted"] = io::interrupted();
  return j;
}

}  // namespace momav::world
