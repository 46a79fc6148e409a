#include "hardware/hardware_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>
#include <algorithm>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::hw {
namespace {

int read_int(const std::string& file, const YAML::Node& n, const std::string& field) {
  if (!n) throw InputError(file, field, "missing");
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "not an integer");
  }
}

double read_positive(const std::string& file, const YAML::Node& n, const std::string& field) {
  double x;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "not a number");
  }
  if (!std::isfinite(x) || !(x > 0)) throw InputError(file, field, "must be a positive number");
  return x;
}

std::uint8_t read_address(const std::string& file, const YAML::Node& n, const std::string& field) {
  const int a = read_int(file, n, field);
  if (a < 0x03 || a > 0x77) throw InputError(file, field, fmt::format("{} is not a 7-bit I2C slave address (0x03-0x77)", a));
  return std::uint8_t(a);
}

// A list of arm indices of length min_n..max_n, each 0..arms-1 (or -1 when allow_unused).
std::vector<int> read_arms(const std::string& file, const YAML::Node& n, const std::string& field, int min_n, int max_n,
                           int arms, bool allow_unused) {
  const std::string count = min_n == max_n ? fmt::format("{}", min_n) : fmt::format("{}-{}", min_n, max_n);
  if (!n || !n.IsSequence() || int(n.size()) < min_n || int(n.size()) > max_n)
    throw InputError(file, field, fmt::format("expected a list of {} arm indices", count));
  std::vector<int> out(n.size());
  for (std::size_t k = 0; k < n.size(); ++k) {
    out[k] = read_int(file, n[k], fmt::format("{}[{}]", field, k));
    if ((out[k] < 0 || out[k] >= arms) && !(allow_unused && out[k] == -1))
      throw InputError(file, fmt::format("{}[{}]", field, k),
                       fmt::format("arm index must be 0..{}{}", arms - 1, allow_unused ? " (or -1: unused)" : ""));
  }
  return out;
}

}  // namespace

namespace {
HardwareConfig parse_unchecked(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(file, "", "expected a YAML mapping");
  HardwareConfig c;
  c.source_file = file;
  if (root["bus"]) {
    if (!root["bus"].IsScalar()) throw InputError(file, "bus", "expected a device path such as /dev/i2c-8");
    c.bus = root["bus"].as<std::string>();
  }
  const YAML::Node m = root["motor_controller"];
  if (!m || !m.IsMap()) throw InputError(file, "motor_controller", "missing");
  c.motor_address = read_address(file, m["address"], "motor_controller.address");
  // The slot count is the arm count: the list's length (the real drone: 6).
  const YAML::Node slots = m["slot_arms"];
  const int arms = slots && slots.IsSequence() ? int(slots.size()) : 0;
  const std::vector<int> motor_slots = read_arms(file, slots, "motor_controller.slot_arms", kMinArmSlots, kMaxArmSlots,
                                                 std::max(arms, 1), false);
  c.arm_count = arms;
  c.motor_slot_arms.fill(-1);
  std::copy(motor_slots.begin(), motor_slots.end(), c.motor_slot_arms.begin());
  if (m["failsafe_timeout_s"]) c.failsafe_timeout_s = read_positive(file, m["failsafe_timeout_s"], "motor_controller.failsafe_timeout_s");
  if (int(std::set<int>(motor_slots.begin(), motor_slots.end()).size()) != arms)
    throw InputError(file, "motor_controller.slot_arms", "must name every arm exactly once");

  const YAML::Node boards = root["arm_controllers"];
  if (!boards || !boards.IsSequence() || boards.size() < 1 || int(boards.size()) > (arms + 1) / 2)
    throw InputError(file, "arm_controllers", fmt::format("expected a list of 1-{} controllers", (arms + 1) / 2));
  c.arm_controller_count = int(boards.size());
  std::set<int> seen_arms, seen_addr{c.motor_address};
  for (int k = 0; k < c.arm_controller_count; ++k) {
    const std::string f = fmt::format("arm_controllers[{}]", k);
    if (!boards[k].IsMap()) throw InputError(file, f, "expected a map with address and slot_arms");
    c.arm_controllers[k].address = read_address(file, boards[k]["address"], f + ".address");
    const std::vector<int> two = read_arms(file, boards[k]["slot_arms"], f + ".slot_arms", 2, 2, arms, true);
    c.arm_controllers[k].slot_arms = {two[0], two[1]};
    if (!seen_addr.insert(c.arm_controllers[k].address).second)
      throw InputError(file, f + ".address", "address used twice");
    for (int a : c.arm_controllers[k].slot_arms)
      if (a >= 0 && !seen_arms.insert(a).second)
        throw InputError(file, f + ".slot_arms", fmt::format("arm {} assigned twice", a));
  }
  if (root["watchdog_hold_s"]) c.watchdog_hold_s = read_positive(file, root["watchdog_hold_s"], "watchdog_hold_s");
  if (const YAML::Node fd = root["failure_detection"]) {
    if (!fd.IsMap()) throw InputError(file, "failure_detection", "expected a mapping");
    FailureDetectionConfig& d = c.failure_detection;
    const std::pair<const char*, double*> keys[] = {
        {"motor_min_throttle", &d.motor_min_throttle},
        {"motor_min_rpm_per_throttle", &d.motor_min_rpm_per_throttle},
        {"motor_min_current_per_throttle_A", &d.motor_min_current_per_throttle_A},
        {"motor_hold_s", &d.motor_hold_s},
        {"motor_spinup_s", &d.motor_spinup_s},
        {"arm_max_error_rad", &d.arm_max_error_rad},
        {"arm_stalled_speed_rad_s", &d.arm_stalled_speed_rad_s},
        {"arm_hold_s", &d.arm_hold_s},
        {"grace_after_arming_s", &d.grace_after_arming_s}};
    for (const auto& kv : fd) {
      const std::string key = kv.first.as<std::string>();
      const std::string field = "failure_detection." + key;
      if (key == "enabled") {
        try {
          d.enabled = kv.second.as<bool>();
        } catch (const YAML::Exception&) {
          throw InputError(file, field, "expected true or false");
        }
        continue;
      }
      bool known = false;
      for (const auto& [name, ptr] : keys)
        if (key == name) *ptr = read_positive(file, kv.second, field), known = true;
      if (!known) throw InputError(file, field, "unknown key");
    }
    if (d.motor_min_throttle >= 1) throw InputError(file, "failure_detection.motor_min_throttle", "must be below 1");
  }
  return c;
}
}  // namespace

HardwareConfig parse_hardware_config(const std::string& text, const std::string& file) {
  try {
    return parse_unchecked(text, file);
  } catch (const YAML::Exception& e) {  // a shape the checks above do not name (fuzz_hardware_config)
    throw InputError(file, "", std::string("unexpected YAML structure: ") + e.what());
  }
}

HardwareConfig simulation_layout(const HardwareConfig& file, int arm_count, const std::array<bool, kMaxArmSlots>& rotating) {
  if (arm_count < kMinArmSlots || arm_count > kMaxArmSlots)
    throw InputError(file.source_file, "motor_controller.slot_arms",
                     fmt::format("a simulated layout has {}-{} arms, not {}", kMinArmSlots, kMaxArmSlots, arm_count));
  HardwareConfig c = file;
  c.source_file = fmt::format("{} (simulated layout for {} arms)", file.source_file, arm_count);
  c.arm_count = arm_count;
  c.motor_slot_arms.fill(-1);
  for (int i = 0; i < arm_count; ++i) c.motor_slot_arms[std::size_t(i)] = i;
  c.arm_controllers = {};
  c.arm_controller_count = 0;
  int address = file.arm_controller_count > 0 ? file.arm_controllers[0].address : 0x10;
  int slot = 0;
  for (int i = 0; i < arm_count; ++i) {
    if (!rotating[std::size_t(i)]) continue;
    if (slot == 0) {
      if (address == c.motor_address) ++address;
      ArmControllerConfig& b = c.arm_controllers[std::size_t(c.arm_controller_count++)];
      b.address = std::uint8_t(address++);
      b.slot_arms = {-1, -1};
    }
    c.arm_controllers[std::size_t(c.arm_controller_count - 1)].slot_arms[std::size_t(slot)] = i;
    slot = 1 - slot;
  }
  return c;
}

HardwareConfig load_hardware_config(const std::string& path) {
  const std::string text = io::read_text_file(path, "hardware file");
  return parse_hardware_config(text, path);
}

}  // namespace momav::hw
