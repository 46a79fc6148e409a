#pragma once
// The remote file (configs/remote/taranis.yaml): serial line, normalisation,
// smoothing, link time-out, channel map, stick ranges, nominal state, arming
// limits, navigation limits, trajectory switches, link-loss reaction. Every
// default is the real setup's (../shared/reference/operator-interface.md).
// Unknown fields, channels outside 0..15 and a channel used twice are
// InputErrors naming the file and field (exit 2).
#include <array>
#include <string>

#include "hardware/radio_stream.hpp"
#include "hardware/serial_port.hpp"

namespace momav::flight {

enum class LinkLossReaction { Land, Cut };
const char* to_string(LinkLossReaction r);

// Operator functions and their SBUS channel (0-based).
enum RemoteFunction : int { kRcX = 0, kRcY, kRcZ, kRcYaw, kRcPitch, kRcRoll, kRcArm, kRcSelect, kRcRun, kRcFunctions };
const char* remote_function_name(int f);  // "x", "y", "z", "yaw", "pitch", "roll", "arm", "trajectory_select", "trajectory_run"

struct StickRange {
  double at_min = 0, at_max = 0;  // set-point at minimum / maximum deflection (m, or rad inside the code)
  double map(double v01) const { return at_min + (at_max - at_min) * v01; }
};

struct RemoteConfig {
  std::string source_file;
  std::string device = "/dev/ttyS3";
  // The receiver's protocol: SBUS (default) or CRSF. `protocol: crsf` makes
  // the serial line 420000 8N1, the range 172..1811 and the frame period
  // 4 ms unless the file sets them.
  hw::RadioProtocol protocol = hw::RadioProtocol::Sbus;
  // The receiver's frame period (SBUS 14 ms; CRSF by its packet rate): paces
  // a byte log replayed into a simulated flight (--remote-replay).
  double frame_period_s = 0.014;
  hw::SerialSettings serial = hw::SerialSettings::usb_passthrough();
  double raw_min = 175, raw_max = 1825;
  double smooth_threshold = 0.002, smooth_fast = 0.20, smooth_slow = 0.02;
  double link_timeout_s = 0.1;
  std::array<int, kRcFunctions> channel{2, 1, 0, 12, 15, 13, 9, 10, 11};
  // x, y, z (m); yaw, pitch, roll (rad).
  std::array<StickRange, 6> stick{StickRange{-1.0, 1.0}, StickRange{1.0, -1.0}, StickRange{-0.15, 0.8},
                                  StickRange{1.5707963267948966, -1.5707963267948966},
                                  StickRange{1.5707963267948966, -1.5707963267948966},
                                  StickRange{-1.5707963267948966, 1.5707963267948966}};
  double switch_threshold = 0.5;
  double centre_min = 0.45, centre_max = 0.55, z_max = 0.05;
  double arm_max_force_xy_N = 5.0, arm_max_force_up_N = 5.0, arm_max_torque_Nm = 0.5;
  double max_velocity_m_s = 1.0, max_acceleration_m_s2 = 0.5;
  double max_angular_velocity_rad_s = 1.571, max_angular_acceleration_rad_s2 = 0.785;
  double feedforward_filter = 0.1;
  double select_position_below = 0.25, select_orientation_below = 0.75;
  double step_m = 0.5, step_deg = 180, step_s = 4.0;
  int revolutions = 10;
  double revolution_s = 8.0;
  LinkLossReaction link_loss = LinkLossReaction::Land;
  double land_rate_m_s = 0.3;
  double touchdown_gap_m = 0.10, touchdown_speed_m_s = 0.05, touchdown_hold_s = 0.3;
};

// Parses the YAML text of a remote file; `filename` names it in errors.
// Throws InputError (never anything else) on any problem.
RemoteConfig parse_remote_config(const std::string& text, const std::string& filename);
RemoteConfig load_remote_config(const std::string& path);
// Switches `c` to protocol p; when that changes it, the serial line, the raw
// range and the frame period become p's defaults (`--remote-protocol`, `momav
// remote --protocol` with a file of the other protocol).
void apply_radio_protocol(RemoteConfig& c, hw::RadioProtocol p);
// "land" / "cut"; InputError(file, field) otherwise.
LinkLossReaction parse_link_loss_reaction(const std::string& s, const std::string& file, const std::string& field);

}  // namespace momav::flight
