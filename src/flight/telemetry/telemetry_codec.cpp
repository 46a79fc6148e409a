#include "flight/telemetry/telemetry_codec.hpp"

#include <cmath>
#include <cstring>

namespace momav::flight {

const char* to_string(TelemetryRadioLink l) {
  switch (l) {
    case TelemetryRadioLink::NotUsed: return "not_used";
    case TelemetryRadioLink::Ok: return "ok";
    case TelemetryRadioLink::FrameLost: return "frame_lost";
    case TelemetryRadioLink::Failsafe: return "failsafe";
    case TelemetryRadioLink::TimedOut: return "timed_out";
    case TelemetryRadioLink::NoLinkQuality: return "no_link_quality";
  }
  return "unknown";
}

std::string format_session_id(std::uint64_t id) {
  static const char* hex = "0123456789abcdef";
  std::string s(16, '0');
  for (int k = 15; k >= 0; --k, id >>= 4) s[std::size_t(k)] = hex[id & 15];
  return s;
}

bool parse_session_id(const std::string& text, std::uint64_t& id) {
  std::size_t b = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X') ? 2 : 0;
  if (text.size() - b < 1 || text.size() - b > 16) return false;
  std::uint64_t v = 0;
  for (; b < text.size(); ++b) {
    const char c = text[b];
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    if (d < 0) return false;
    v = v << 4 | std::uint64_t(d);
  }
  if (v == 0) return false;
  id = v;
  return true;
}

const char* to_string(TelemetryError e) {
  switch (e) {
    case TelemetryError::None: return "none";
    case TelemetryError::Foreign: return "foreign";
    case TelemetryError::WrongVersion: return "wrong_version";
    case TelemetryError::BadLength: return "bad_length";
    case TelemetryError::BadField: return "bad_field";
  }
  return "unknown";
}

namespace {

// Little-endian writer/reader over a buffer whose size was checked up front.
struct Writer {
  std::uint8_t* p;
  void u8(std::uint8_t v) { *p++ = v; }
  void u16(std::uint16_t v) {
    for (int k = 0; k < 2; ++k) *p++ = std::uint8_t(v >> (8 * k));
  }
  void u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) *p++ = std::uint8_t(v >> (8 * k));
  }
  void u64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) *p++ = std::uint8_t(v >> (8 * k));
  }
  void f32(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    u64(u);
  }
  template <std::size_t N>
  void f32s(const std::array<float, N>& a, std::size_t from = 0, std::size_t to = N) {
    for (std::size_t k = from; k < to; ++k) f32(a[k]);
  }
};

struct Reader {
  const std::uint8_t* p;
  std::uint8_t u8() { return *p++; }
  std::uint16_t u16() {
    std::uint16_t v = 0;
    for (int k = 0; k < 2; ++k) v = std::uint16_t(v | std::uint16_t(*p++) << (8 * k));
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= std::uint32_t(*p++) << (8 * k);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= std::uint64_t(*p++) << (8 * k);
    return v;
  }
  float f32() {
    const std::uint32_t u = u32();
    float v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  double f64() {
    const std::uint64_t u = u64();
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  template <std::size_t N>
  void f32s(std::array<float, N>& a, std::size_t from = 0, std::size_t to = N) {
    for (std::size_t k = from; k < to; ++k) a[k] = f32();
  }
};

constexpr std::size_t kArms1 = TelemetryFrame::kArmsVersion1;
constexpr std::size_t kArmsAll = TelemetryFrame::kArms;

constexpr std::size_t kHeaderBytes = 8;  // magic, version, length

}  // namespace

std::size_t encode_telemetry(const TelemetryFrame& f, std::uint8_t* out, std::size_t capacity) {
  std::size_t event_len = 0;
  while (event_len < std::size_t(TelemetryFrame::kMaxEventChars - 1) && f.last_event[event_len] != 0) ++event_len;
  const std::size_t n = kTelemetryFixedBytes + event_len + kTelemetryTailBytes;
  if (out == nullptr || capacity < n) return 0;
  Writer w{out};
  for (char c : kTelemetryMagic) w.u8(std::uint8_t(c));
  w.u16(kTelemetryVersion);
  w.u16(std::uint16_t(n));
  w.u32(f.sequence);
  w.u32(f.sender_dropped);
  w.f64(f.t_s);
  w.u8(f.arm_state);
  w.u8(f.fault);
  w.u8(f.radio_link);
  w.u8(f.allocator_status);
  w.u8(f.iterations);
  w.u8(f.arm_count);
  w.u16(f.event_count);
  w.f32s(f.position_m);
  w.f32s(f.orientation_wxyz);
  w.f32s(f.setpoint_position_m);
  w.f32s(f.setpoint_orientation_wxyz);
  w.f32(f.position_error_mm);
  w.f32(f.orientation_error_deg);
  w.f32s(f.force_world_N);
  w.f32s(f.torque_world_Nm);
  w.f32s(f.throttle, 0, kArms1);
  w.f32s(f.arm_setpoint_rad, 0, kArms1);
  w.f32s(f.arm_angle_rad, 0, kArms1);
  w.f32s(f.current_A, 0, kArms1);
  w.f32s(f.rpm, 0, kArms1);
  w.f32(f.voltage_V);
  w.f32(f.compute_us);
  w.u8(std::uint8_t(event_len));
  std::memcpy(w.p, f.last_event.data(), event_len);
  w.p += event_len;
  // Version 2: arms 6-11, then the link quality.
  w.f32s(f.throttle, kArms1, kArmsAll);
  w.f32s(f.arm_setpoint_rad, kArms1, kArmsAll);
  w.f32s(f.arm_angle_rad, kArms1, kArmsAll);
  w.f32s(f.current_A, kArms1, kArmsAll);
  w.f32s(f.rpm, kArms1, kArmsAll);
  const int lq = f.radio_link_quality_pct;
  w.u8(lq >= 0 && lq <= 254 ? std::uint8_t(lq) : std::uint8_t(255));
  // Version 3: the session.
  w.u64(f.session_id);
  return n;
}

TelemetryDecoded decode_telemetry(const std::uint8_t* data, std::size_t n) {
  TelemetryDecoded d;
  if (data == nullptr || n < kHeaderBytes || std::memcmp(data, kTelemetryMagic, 4) != 0) {
    d.error = TelemetryError::Foreign;
    return d;
  }
  Reader r{data + 4};
  d.version = r.u16();
  if (d.version < 1 || d.version > kTelemetryVersion) {
    d.error = TelemetryError::WrongVersion;
    return d;
  }
  const std::uint16_t length = r.u16();
  if (n < kTelemetryFixedBytes || length != n) {
    d.error = TelemetryError::BadLength;
    return d;
  }
  TelemetryFrame& f = d.frame;
  f.sequence = r.u32();
  f.sender_dropped = r.u32();
  f.t_s = r.f64();
  f.arm_state = r.u8();
  f.fault = r.u8();
  f.radio_link = r.u8();
  f.allocator_status = r.u8();
  f.iterations = r.u8();
  f.arm_count = r.u8();
  f.event_count = r.u16();
  r.f32s(f.position_m);
  r.f32s(f.orientation_wxyz);
  r.f32s(f.setpoint_position_m);
  r.f32s(f.setpoint_orientation_wxyz);
  f.position_error_mm = r.f32();
  f.orientation_error_deg = r.f32();
  r.f32s(f.force_world_N);
  r.f32s(f.torque_world_Nm);
  r.f32s(f.throttle, 0, kArms1);
  r.f32s(f.arm_setpoint_rad, 0, kArms1);
  r.f32s(f.arm_angle_rad, 0, kArms1);
  r.f32s(f.current_A, 0, kArms1);
  r.f32s(f.rpm, 0, kArms1);
  f.voltage_V = r.f32();
  f.compute_us = r.f32();
  const std::size_t event_len = r.u8();
  if (event_len > std::size_t(TelemetryFrame::kMaxEventChars - 1)) {
    d.error = TelemetryError::BadField;
    return d;
  }
  const std::size_t tail = telemetry_tail_bytes(d.version);
  if (kTelemetryFixedBytes + event_len + tail != n) {
    d.error = TelemetryError::BadLength;
    return d;
  }
  // The encoder sends the text up to its NUL: a NUL inside it would decode to
  // a shorter text than the datagram carries (fuzz_telemetry_datagram finding).
  if (std::memchr(r.p, 0, event_len) != nullptr) {
    d.error = TelemetryError::BadField;
    return d;
  }
  std::memcpy(f.last_event.data(), r.p, event_len);
  f.last_event[event_len] = 0;
  r.p += event_len;
  if (d.version >= 2) {
    r.f32s(f.throttle, kArms1, kArmsAll);
    r.f32s(f.arm_setpoint_rad, kArms1, kArmsAll);
    r.f32s(f.arm_angle_rad, kArms1, kArmsAll);
    r.f32s(f.current_A, kArms1, kArmsAll);
    r.f32s(f.rpm, kArms1, kArmsAll);
    const std::uint8_t lq = r.u8();
    f.radio_link_quality_pct = lq == 255 ? std::int16_t(-1) : std::int16_t(lq);
  }
  if (d.version >= 3) f.session_id = r.u64();
  const std::size_t max_arms = d.version >= 2 ? kArmsAll : kArms1;
  if (!std::isfinite(f.t_s) || f.arm_count > max_arms || f.allocator_status > 2) {
    d.error = TelemetryError::BadField;
    return d;
  }
  return d;
}

}  // namespace momav::flight
