#include "monitor/telemetry_json.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "flight/arming_state.hpp"

namespace momav::monitor {
using namespace momav::flight;

namespace {

std::string code_name(const char* name, std::uint8_t code) {
  if (name && std::string(name) != "?" && std::string(name) != "unknown") return name;
  return "code " + std::to_string(code);
}

template <std::size_t N>
nlohmann::json arr(const std::array<float, N>& a, int n = int(N)) {
  nlohmann::json j = nlohmann::json::array();
  for (int k = 0; k < n; ++k) j.push_back(std::isfinite(a[k]) ? nlohmann::json(double(a[k])) : nlohmann::json(nullptr));
  return j;
}

nlohmann::json num(float v) { return std::isfinite(v) ? nlohmann::json(double(v)) : nlohmann::json(nullptr); }

// Event text as valid UTF-8 (a foreign sender may put any bytes there).
std::string printable(const char* s) {
  std::string out;
  for (; *s; ++s) out += (*s >= 0x20 && *s < 0x7f) ? *s : '?';
  return out;
}

}  // namespace

std::array<double, 3> rpy_deg(const std::array<float, 4>& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double k = 180.0 / M_PI;
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {k * roll, k * pitch, k * yaw};
}

nlohmann::json frame_to_json(const TelemetryFrame& f) {
  static const char* kAlloc[] = {"converged", "fallback", "fault"};
  const int n = std::min<int>(f.arm_count, TelemetryFrame::kArms);
  nlohmann::json j;
  j["t_s"] = f.t_s;
  j["sequence"] = f.sequence;
  j["arm_state"] = code_name(f.arm_state <= 2 ? to_string(ArmState(f.arm_state)) : nullptr, f.arm_state);
  j["fault"] = code_name(to_string(Fault(f.fault)), f.fault);
  j["radio_link"] = code_name(to_string(TelemetryRadioLink(f.radio_link)), f.radio_link);
  j["radio_link_quality_pct"] = f.radio_link_quality_pct >= 0 ? nlohmann::json(f.radio_link_quality_pct) : nlohmann::json(nullptr);
  j["allocator_status"] = f.allocator_status <= 2 ? kAlloc[f.allocator_status] : "unknown";
  j["iterations"] = f.iterations;
  j["arm_count"] = f.arm_count;
  j["position_m"] = arr(f.position_m);
  j["orientation_wxyz"] = arr(f.orientation_wxyz);
  j["setpoint_position_m"] = arr(f.setpoint_position_m);
  j["setpoint_orientation_wxyz"] = arr(f.setpoint_orientation_wxyz);
  const auto rpy = rpy_deg(f.orientation_wxyz), sp_rpy = rpy_deg(f.setpoint_orientation_wxyz);
  auto rpy_json = [](const std::array<double, 3>& a) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : a) r.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
    return r;
  };
  j["orientation_rpy_deg"] = rpy_json(rpy);
  j["setpoint_orientation_rpy_deg"] = rpy_json(sp_rpy);
  j["position_error_mm"] = num(f.position_error_mm);
  j["orientation_error_deg"] = num(f.orientation_error_deg);
  j["force_world_N"] = arr(f.force_world_N);
  j["torque_world_Nm"] = arr(f.torque_world_Nm);
  j["throttle"] = arr(f.throttle, n);
  j["arm_setpoint_rad"] = arr(f.arm_setpoint_rad, n);
  j["arm_angle_rad"] = arr(f.arm_angle_rad, n);
  j["current_A"] = arr(f.current_A, n);
  j["rpm"] = arr(f.rpm, n);
  j["voltage_V"] = num(f.voltage_V);
  j["compute_us"] = num(f.compute_us);
  j["event_count"] = f.event_count;
  j["last_event"] = printable(f.last_event.data());
  j["sender_dropped"] = f.sender_dropped;
  return j;
}

}  // namespace momav::monitor
