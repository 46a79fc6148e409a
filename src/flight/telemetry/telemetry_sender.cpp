#include "flight/telemetry/telemetry_sender.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <chrono>
#include <netdb.h>
#include <random>
#include <sys/socket.h>
#include <unistd.h>

#include "io/errors.hpp"

namespace momav::flight {

TelemetryTarget parse_telemetry_url(const std::string& url, const std::string& option) {
  const std::string scheme = "udp://";
  auto bad = [&](const std::string& why) { return InputError("", option, "'" + url + "': " + why + " (expected udp://HOST:PORT)"); };
  if (url.compare(0, scheme.size(), scheme) != 0) throw bad("not a udp:// address");
  const std::string rest = url.substr(scheme.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) throw bad("no host or port");
  TelemetryTarget t;
  t.host = rest.substr(0, colon);
  const std::string port = rest.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) throw bad("bad port");
  t.port = std::stoi(port);
  if (t.port < 1 || t.port > 65535) throw bad("port must be 1..65535");
  return t;
}

TelemetrySender::TelemetrySender(const std::string& url, double rate_hz, const std::string& option) : url_(url) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz)) throw InputError("", option + "-rate-hz", "must be > 0");
  period_s_ = 1.0 / rate_hz;
  const TelemetryTarget t = parse_telemetry_url(url, option);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  const int rc = ::getaddrinfo(t.host.c_str(), std::to_string(t.port).c_str(), &hints, &res);
  if (rc != 0 || res == nullptr)
    throw InputError("", option, "cannot resolve '" + t.host + "': " + ::gai_strerror(rc));
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0 || ::connect(fd_, res->ai_addr, res->ai_addrlen) < 0) {
    const int e = errno;
    ::freeaddrinfo(res);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw InputError("", option, "cannot open UDP socket to " + url + ": " + std::strerror(e));
  }
  ::freeaddrinfo(res);
  // The session: 64 random bits (the kernel's entropy, mixed with the clock in case it is weak).
  std::random_device rd;
  std::uint64_t id = (std::uint64_t(rd()) << 32) ^ std::uint64_t(rd()) ^
                     std::uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()) * 0x9E3779B97F4A7C15ULL;
  frame_.session_id = id ? id : 1;
}

TelemetrySender::~TelemetrySender() {
  if (fd_ >= 0) ::close(fd_);
}

void TelemetrySender::on_tick(const FlightTick& tick) {
  const FlightLogRow& r = tick.row;
  const int events = tick.log.events();
  const std::uint8_t fault = std::uint8_t(tick.fault);
  const bool due = r.t_s >= next_t_ - 1e-9;
  const bool changed = first_ || r.state != last_state_ || fault != last_fault_ || events != last_events_;
  if (!due && !changed) return;
  if (due) next_t_ = (first_ || r.t_s > next_t_ + period_s_) ? r.t_s + period_s_ : next_t_ + period_s_;
  first_ = false;
  const int prev_events = last_events_;
  last_state_ = r.state;
  last_fault_ = fault;
  last_events_ = events;

  TelemetryFrame& f = frame_;
  f.sequence = ++sequence_;
  f.sender_dropped = std::uint32_t(dropped_);
  f.t_s = r.t_s;
  f.arm_state = r.state;
  f.fault = fault;
  f.radio_link = tick.radio_link;
  f.radio_link_quality_pct = r.radio_link_quality_pct;
  f.allocator_status = r.allocator_status;
  f.iterations = r.iterations;
  f.arm_count = std::uint8_t(std::min(tick.log.arm_count(), TelemetryFrame::kArms));
  f.position_m = r.position_m;
  f.orientation_wxyz = r.orientation_wxyz;
  f.setpoint_position_m = r.setpoint_position_m;
  f.setpoint_orientation_wxyz = r.setpoint_orientation_wxyz;
  f.position_error_mm = r.position_error_mm;
  f.orientation_error_deg = r.orientation_error_deg;
  f.force_world_N = r.force_world_N;
  f.torque_world_Nm = r.torque_world_Nm;
  f.throttle = r.throttle;
  f.arm_setpoint_rad = r.arm_setpoint_rad;
  f.arm_angle_rad = r.arm_angle_rad;
  f.current_A = r.current_A;
  f.rpm = r.rpm;
  f.voltage_V = r.voltage_V;
  f.compute_us = r.compute_us;
  // Events that came since the last datagram but before the latest one (e.g. the
  // start-up line before the first tick) each get a datagram of their own first.
  const int first_new = std::max(prev_events + 1, events - kMaxCatchUp + 1);
  for (int k = first_new; k < events; ++k) {
    f.event_count = std::uint16_t(k);
    std::snprintf(f.last_event.data(), f.last_event.size(), "%s", tick.log.event_text(k - 1));
    send_frame();
    f.sequence = ++sequence_;
  }
  f.event_count = std::uint16_t(events);
  if (events > 0)
    std::snprintf(f.last_event.data(), f.last_event.size(), "%s", tick.log.event_text(events - 1));
  else
    f.last_event[0] = 0;
  send_frame();
}

void TelemetrySender::send_frame() {
  frame_.sender_dropped = std::uint32_t(dropped_);
  const std::size_t n = encode_telemetry(frame_, buf_.data(), buf_.size());
  const ssize_t s = ::send(fd_, buf_.data(), n, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (s == ssize_t(n))
    ++sent_;
  else if (s < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS))
    ++dropped_;
  else
    ++errors_;
}

}  // namespace momav::flight
