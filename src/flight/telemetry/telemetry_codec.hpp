#pragma once
// The telemetry datagram of `momav fly --telemetry udp://HOST:PORT` (read by
// `momav monitor`): one flight-loop tick's state in a versioned, little-endian
// binary layout (docs/monitor.md has the byte table).
//
// Version rule: fields are only ever added; each addition bumps `version`
// and the decoder keeps accepting every older version it knows (fields a
// datagram does not carry stay at their defaults). A datagram of an unknown
// (newer) version is rejected as WrongVersion, never half-read.
//
// encode_telemetry() and decode_telemetry() are pure functions over byte
// buffers: no allocation, no state, safe on any input (decode checks every
// length, enum and count before using it).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace momav::flight {

// Radio link of the operator's remote, as the flight software sees it.
// NotUsed: no remote in this setup (the simulator, the stdin arm command).
// NoLinkQuality: the receiver reports link quality 0 (CRSF link statistics).
enum class TelemetryRadioLink : std::uint8_t {
  NotUsed = 0,
  Ok = 1,
  FrameLost = 2,
  Failsafe = 3,
  TimedOut = 4,
  NoLinkQuality = 5
};
const char* to_string(TelemetryRadioLink l);

struct TelemetryFrame {
  static constexpr int kArms = 12;       // capacity; version 1 carried 6
  static constexpr int kArmsVersion1 = 6;
  static constexpr int kMaxEventChars = 200;  // = FlightLog::kEventChars (including the NUL)

  std::uint32_t sequence = 0;        // counts datagrams built by the sender, from 1
  std::uint32_t sender_dropped = 0;  // datagrams the sender dropped (socket would block) so far
  double t_s = 0;                    // flight time, s (the flight log's t_s)
  // Codes that may grow without a version bump (a decoder shows unknown ones as numbers):
  std::uint8_t arm_state = 0;        // ArmState: 0 disarmed, 1 armed, 2 faulted
  std::uint8_t fault = 0;            // Fault (arming_state.hpp), 0 none
  std::uint8_t radio_link = 0;       // TelemetryRadioLink
  std::uint8_t allocator_status = 0; // 0 converged, 1 fallback, 2 fault
  std::uint8_t iterations = 0;       // allocator iterations this tick
  std::uint8_t arm_count = kArmsVersion1;  // arms in use (the rest of the arrays is 0)
  std::array<float, 3> position_m{}, setpoint_position_m{};
  std::array<float, 4> orientation_wxyz{}, setpoint_orientation_wxyz{};
  float position_error_mm = 0, orientation_error_deg = 0;
  std::array<float, 3> force_world_N{}, torque_world_Nm{};
  std::array<float, kArms> throttle{}, arm_setpoint_rad{}, arm_angle_rad{}, current_A{}, rpm{};
  float voltage_V = 0;
  float compute_us = 0;
  // Events (arming, faults, ...): how many the flight has had so far and the
  // text of the latest one ("" when none). The sender sends a datagram on
  // every tick that adds an event, so each event is carried unless dropped.
  std::uint16_t event_count = 0;
  std::array<char, kMaxEventChars> last_event{};  // NUL-terminated
  // Version 2: the receiver's uplink link quality in percent (CRSF link
  // statistics), -1 when none was reported (SBUS, no remote, version 1).
  std::int16_t radio_link_quality_pct = -1;
  // Version 3: the sender's session, a random number drawn once per flight (never 0), so a
  // receiver tells two flights (two drones, a restarted one) apart; 0 in versions 1-2.
  std::uint64_t session_id = 0;
};

// A session id as 16 lowercase hex digits, and back (accepts an optional 0x; false when malformed or 0).
std::string format_session_id(std::uint64_t id);
bool parse_session_id(const std::string& text, std::uint64_t& id);

inline constexpr char kTelemetryMagic[4] = {'M', 'T', 'L', 'M'};
// Version 2 appends after the event text the per-arm values of arms 6-11
// (throttle, arm_setpoint_rad, arm_angle_rad, current_A, rpm: 6 floats each,
// 120 bytes), then one byte of radio link quality (percent, 255 = not
// reported). Version 3 appends the session id (u64). Versions 1 (six arms,
// no link quality) and 2 (no session) are still decoded.
inline constexpr std::uint16_t kTelemetryVersion = 3;
// Fixed part of a version-1 datagram; the event text (event_len bytes) follows.
inline constexpr std::size_t kTelemetryFixedBytes = 249;
inline constexpr std::size_t kTelemetryArmsExtensionBytes = 5 * 4 * (TelemetryFrame::kArms - TelemetryFrame::kArmsVersion1);
inline constexpr std::size_t kTelemetryTailBytesV2 = kTelemetryArmsExtensionBytes + 1;  // version 2's bytes after the text
inline constexpr std::size_t kTelemetryTailBytes = kTelemetryTailBytesV2 + 8;          // version 3's: + session id
// Bytes after the event text in a datagram of `version` (1..kTelemetryVersion).
constexpr std::size_t telemetry_tail_bytes(std::uint16_t version) {
  return version >= 3 ? kTelemetryTailBytes : version == 2 ? kTelemetryTailBytesV2 : 0;
}
inline constexpr std::size_t kTelemetryMaxBytes =
    kTelemetryFixedBytes + TelemetryFrame::kMaxEventChars - 1 + kTelemetryTailBytes;

enum class TelemetryError : std::uint8_t {
  None = 0,
  Foreign,      // too short for a header, or not the MTLM magic: someone else's datagram
  WrongVersion, // magic right, version unknown to this decoder
  BadLength,    // the datagram's length disagrees with its header (truncated or padded)
  BadField,     // t_s not finite, arm_count > 12 (version 1: > 6), allocator_status > 2, event text too long or holding a NUL
};
const char* to_string(TelemetryError e);

// Bytes written (<= kTelemetryMaxBytes; a kTelemetryVersion datagram), or 0 when `capacity` is too small.
// Enums and counts are written as they are (the decoder validates them); the
// event text is cut at kMaxEventChars - 1 characters.
std::size_t encode_telemetry(const TelemetryFrame& f, std::uint8_t* out, std::size_t capacity);

struct TelemetryDecoded {
  TelemetryError error = TelemetryError::None;
  std::uint16_t version = 0;  // as read from the datagram (0 when not even the header was there)
  TelemetryFrame frame;       // valid only when ok()
  bool ok() const { return error == TelemetryError::None; }
};
TelemetryDecoded decode_telemetry(const std::uint8_t* data, std::size_t n);

}  // namespace momav::flight
