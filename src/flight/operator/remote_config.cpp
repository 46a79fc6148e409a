#include "flight/operator/remote_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"
#include "io/yaml_keys.hpp"

namespace momav::flight {

const char* to_string(LinkLossReaction r) { return r == LinkLossReaction::Land ? "land" : "cut"; }

const char* remote_function_name(int f) {
  static const char* n[] = {"x", "y", "z", "yaw", "pitch", "roll", "arm", "trajectory_select", "trajectory_run"};
  return f >= 0 && f < kRcFunctions ? n[f] : "?";
}

void apply_radio_protocol(RemoteConfig& c, hw::RadioProtocol p) {
  if (p == c.protocol) return;
  c.protocol = p;
  c.serial = hw::default_serial_settings(p);
  hw::default_raw_range(p, c.raw_min, c.raw_max);
  c.frame_period_s = p == hw::RadioProtocol::Crsf ? 0.004 : 0.014;
}

LinkLossReaction parse_link_loss_reaction(const std::string& s, const std::string& file, const std::string& field) {
  if (s == "land") return LinkLossReaction::Land;
  if (s == "cut") return LinkLossReaction::Cut;
  throw InputError(file, field, "expected land or cut, got '" + s + "'");
}

namespace {

struct Reader {
  std::string file;

  void keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
    if (!map.IsMap()) throw InputError(file, where, "expected a map");
    io::check_yaml_keys(map, allowed, file, where);
  }
  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) throw InputError(file, field, "expected a number");
    double x;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(file, field, "not a number");
    }
    if (!std::isfinite(x)) throw InputError(file, field, "not finite");
    return x;
  }
  // Reads into `into` when present; checks lo <= x <= hi (open bounds with
  // strict).
  void num(const YAML::Node& map, const char* key, const std::string& where, double& into, double lo, double hi,
           bool strict_lo = false) const {
    const YAML::Node n = map[key];
    if (!n) return;
    const std::string f = where + "." + key;
    const double x = number(n, f);
    if (x < lo || x > hi || (strict_lo && x == lo))
      throw InputError(file, f, fmt::format("{} is out of range ({}{}, {}]", x, strict_lo ? "(" : "[", lo, hi));
    into = x;
  }
  int integer(const YAML::Node& n, const std::string& field, int lo, int hi) const {
    const double x = number(n, field);
    if (x != std::floor(x)) throw InputError(file, field, "not an integer");
    if (x < lo || x > hi) throw InputError(file, field, fmt::format("{} is out of range {}..{}", x, lo, hi));
    return int(x);
  }
  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) throw InputError(file, field, "expected a text value");
    return n.as<std::string>();
  }
};

constexpr double kDeg = M_PI / 180.0;

// One reader per section of the remote file.
void read_serial(const Reader& r, const YAML::Node& s, RemoteConfig& c) {
  r.keys(s, {"device", "baud", "parity", "stop_bits", "read_timeout_s"}, "serial");
  if (s["device"]) c.device = r.text(s["device"], "serial.device");
  if (s["baud"]) c.serial.baud = r.integer(s["baud"], "serial.baud", 50, 4000000);
  if (s["parity"]) {
    const std::string p = r.text(s["parity"], "serial.parity");
    if (p == "none")
      c.serial.parity = 'N';
    else if (p == "even")
      c.serial.parity = 'E';
    else if (p == "odd")
      c.serial.parity = 'O';
    else
      throw InputError(r.file, "serial.parity", "expected none, even or odd, got '" + p + "'");
  }
  if (s["stop_bits"]) c.serial.stop_bits = r.integer(s["stop_bits"], "serial.stop_bits", 1, 2);
  r.num(s, "read_timeout_s", "serial", c.serial.read_timeout_s, 0, 25.5);
}

// protocol: sbus | crsf, read first: it sets the serial line's and the range's defaults.
void read_protocol(const Reader& r, const YAML::Node& root, RemoteConfig& c) {
  const std::string p = r.text(root["protocol"], "protocol");
  hw::RadioProtocol v;
  if (!hw::parse_radio_protocol(p, v)) throw InputError(r.file, "protocol", "expected sbus or crsf, got '" + p + "'");
  apply_radio_protocol(c, v);
}

void read_frame_period(const Reader& r, const YAML::Node& root, RemoteConfig& c) {
  c.frame_period_s = r.number(root["frame_period_s"], "frame_period_s");
  if (!(c.frame_period_s >= 0.0005 && c.frame_period_s <= 1))
    throw InputError(r.file, "frame_period_s", fmt::format("{} is out of range [0.0005, 1] s", c.frame_period_s));
}

void read_normalisation(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n, {"raw_min", "raw_max"}, "normalisation");
  r.num(n, "raw_min", "normalisation", c.raw_min, 0, 2047);
  r.num(n, "raw_max", "normalisation", c.raw_max, 0, 2047);
  if (!(c.raw_max > c.raw_min)) throw InputError(r.file, "normalisation.raw_max", "must be above raw_min");
}

void read_smoothing(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n, {"threshold", "fast_gain", "slow_gain"}, "smoothing");
  r.num(n, "threshold", "smoothing", c.smooth_threshold, 0, 1);
  r.num(n, "fast_gain", "smoothing", c.smooth_fast, 0, 1, true);
  r.num(n, "slow_gain", "smoothing", c.smooth_slow, 0, 1, true);
}

void read_link_timeout(const Reader& r, const YAML::Node& root, RemoteConfig& c) {
  c.link_timeout_s = r.number(root["link_timeout_s"], "link_timeout_s");
  if (!(c.link_timeout_s > 0 && c.link_timeout_s <= 5))
    throw InputError(r.file, "link_timeout_s", fmt::format("{} is out of range (0, 5] s", c.link_timeout_s));
}

void read_channels(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  std::set<std::string> names;
  for (int f = 0; f < kRcFunctions; ++f) names.insert(remote_function_name(f));
  r.keys(n, names, "channels");
  for (int f = 0; f < kRcFunctions; ++f)
    if (n[remote_function_name(f)])
      c.channel[f] = r.integer(n[remote_function_name(f)], std::string("channels.") + remote_function_name(f), 0, 15);
  for (int f = 0; f < kRcFunctions; ++f)
    for (int g = 0; g < f; ++g)
      if (c.channel[f] == c.channel[g])
        throw InputError(r.file, std::string("channels.") + remote_function_name(f),
                         fmt::format("channel {} is already used by {}", c.channel[f], remote_function_name(g)));
}

void read_sticks(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  static const char* keys[6] = {"x_m", "y_m", "z_m", "yaw_deg", "pitch_deg", "roll_deg"};
  r.keys(n, {keys, keys + 6}, "sticks");
  for (int k = 0; k < 6; ++k) {
    const YAML::Node s = n[keys[k]];
    if (!s) continue;
    const std::string f = std::string("sticks.") + keys[k];
    if (!s.IsSequence() || s.size() != 2) throw InputError(r.file, f, "expected [at minimum, at maximum]");
    const double a = r.number(s[0], f + "[0]"), b = r.number(s[1], f + "[1]");
    const double lim = k < 3 ? 10.0 : 180.0;
    if (std::abs(a) > lim || std::abs(b) > lim)
      throw InputError(r.file, f, fmt::format("out of range (at most {} {})", lim, k < 3 ? "m" : "deg"));
    c.stick[k] = k < 3 ? StickRange{a, b} : StickRange{a * kDeg, b * kDeg};
  }
}

void read_switch_threshold(const Reader& r, const YAML::Node& root, RemoteConfig& c) {
  c.switch_threshold = r.number(root["switch_threshold"], "switch_threshold");
  if (!(c.switch_threshold > 0 && c.switch_threshold < 1))
    throw InputError(r.file, "switch_threshold", "must be in (0, 1)");
}

void read_nominal(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n, {"centre_min", "centre_max", "z_max"}, "nominal");
  r.num(n, "centre_min", "nominal", c.centre_min, 0, 1);
  r.num(n, "centre_max", "nominal", c.centre_max, 0, 1);
  r.num(n, "z_max", "nominal", c.z_max, 0, 1);
  if (!(c.centre_min < c.centre_max)) throw InputError(r.file, "nominal.centre_max", "must be above centre_min");
}

void read_arming(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n, {"max_force_xy_N", "max_force_up_N", "max_torque_Nm"}, "arming");
  r.num(n, "max_force_xy_N", "arming", c.arm_max_force_xy_N, 0, 1e3, true);
  r.num(n, "max_force_up_N", "arming", c.arm_max_force_up_N, 0, 1e3, true);
  r.num(n, "max_torque_Nm", "arming", c.arm_max_torque_Nm, 0, 1e2, true);
}

void read_navigation(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n,
         {"max_velocity_m_s", "max_acceleration_m_s2", "max_angular_velocity_rad_s", "max_angular_acceleration_rad_s2",
          "feedforward_filter"},
         "navigation");
  r.num(n, "max_velocity_m_s", "navigation", c.max_velocity_m_s, 0, 20, true);
  r.num(n, "max_acceleration_m_s2", "navigation", c.max_acceleration_m_s2, 0, 50, true);
  r.num(n, "max_angular_velocity_rad_s", "navigation", c.max_angular_velocity_rad_s, 0, 50, true);
  r.num(n, "max_angular_acceleration_rad_s2", "navigation", c.max_angular_acceleration_rad_s2, 0, 500, true);
  r.num(n, "feedforward_filter", "navigation", c.feedforward_filter, 0, 1, true);
}

void read_trajectories(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n, {"position_below", "orientation_below", "step_m", "step_deg", "step_s", "revolutions", "revolution_s"},
         "trajectories");
  r.num(n, "position_below", "trajectories", c.select_position_below, 0, 1);
  r.num(n, "orientation_below", "trajectories", c.select_orientation_below, 0, 1);
  if (c.select_orientation_below < c.select_position_below)
    throw InputError(r.file, "trajectories.orientation_below", "must not be below position_below");
  r.num(n, "step_m", "trajectories", c.step_m, 0, 5);
  r.num(n, "step_deg", "trajectories", c.step_deg, 0, 360);
  r.num(n, "step_s", "trajectories", c.step_s, 0, 600, true);
  if (n["revolutions"]) c.revolutions = r.integer(n["revolutions"], "trajectories.revolutions", 1, 1000);
  r.num(n, "revolution_s", "trajectories", c.revolution_s, 0, 600, true);
}

void read_link_loss(const Reader& r, const YAML::Node& n, RemoteConfig& c) {
  r.keys(n, {"reaction", "land_rate_m_s", "touchdown_gap_m", "touchdown_speed_m_s", "touchdown_hold_s"}, "link_loss");
  if (n["reaction"])
    c.link_loss = parse_link_loss_reaction(r.text(n["reaction"], "link_loss.reaction"), r.file, "link_loss.reaction");
  r.num(n, "land_rate_m_s", "link_loss", c.land_rate_m_s, 0, 2, true);
  r.num(n, "touchdown_gap_m", "link_loss", c.touchdown_gap_m, 0, 1, true);
  r.num(n, "touchdown_speed_m_s", "link_loss", c.touchdown_speed_m_s, 0, 1, true);
  r.num(n, "touchdown_hold_s", "link_loss", c.touchdown_hold_s, 0, 10);
}

}  // namespace

RemoteConfig parse_remote_config(const std::string& yaml, const std::string& filename) {
  const Reader r{filename};
  RemoteConfig c;
  c.source_file = filename;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError(filename, "", fmt::format("YAML syntax error at line {}: {}", e.mark.line + 1, e.msg));
  } catch (const YAML::Exception& e) {
    throw InputError(filename, "", std::string("not valid YAML: ") + e.what());
  }
  if (root.IsNull()) return c;  // an empty file: every default
  try {
    r.keys(root,
           {"protocol", "frame_period_s", "serial", "normalisation", "smoothing", "link_timeout_s", "channels",
            "sticks", "switch_threshold", "nominal", "arming", "navigation", "trajectories", "link_loss"},
           "");
    if (root["protocol"]) read_protocol(r, root, c);
    if (root["frame_period_s"]) read_frame_period(r, root, c);
    if (const YAML::Node n = root["serial"]) read_serial(r, n, c);
    if (const YAML::Node n = root["normalisation"]) read_normalisation(r, n, c);
    if (const YAML::Node n = root["smoothing"]) read_smoothing(r, n, c);
    if (root["link_timeout_s"]) read_link_timeout(r, root, c);
    if (const YAML::Node n = root["channels"]) read_channels(r, n, c);
    if (const YAML::Node n = root["sticks"]) read_sticks(r, n, c);
    if (root["switch_threshold"]) read_switch_threshold(r, root, c);
    if (const YAML::Node n = root["nominal"]) read_nominal(r, n, c);
    if (const YAML::Node n = root["arming"]) read_arming(r, n, c);
    if (const YAML::Node n = root["navigation"]) read_navigation(r, n, c);
    if (const YAML::Node n = root["trajectories"]) read_trajectories(r, n, c);
    if (const YAML::Node n = root["link_loss"]) read_link_loss(r, n, c);
  } catch (const YAML::Exception& e) {
    throw InputError(filename, "", std::string("malformed YAML: ") + e.what());
  }
  return c;
}

RemoteConfig load_remote_config(const std::string& path) {
  const std::string text = io::read_text_file(path, "remote file");
  return parse_remote_config(text, path);
}

}  // namespace momav::flight
