#pragma once
// The telemetry stream of `momav fly --telemetry udp://HOST:PORT`: a tick
// observer that encodes the flight loop's state (flight/telemetry/telemetry_codec.hpp)
// into a preallocated buffer and sends it as one UDP datagram, at most
// rate_hz (flight time) plus once on every tick that changes the arming
// state, the fault or the events (every new event gets its own datagram,
// up to kMaxCatchUp per tick). The send never blocks (MSG_DONTWAIT) and
// never allocates: when the socket would block, the datagram is dropped and
// counted, never queued. Errors (e.g. nobody listening) are counted, never
// thrown inside the loop.
#include <array>
#include <cstdint>
#include <string>

#include "flight/telemetry/telemetry_codec.hpp"
#include "flight/tick_observer.hpp"

namespace momav::flight {

struct TelemetryTarget {
  std::string host;
  int port = 0;
};
// "udp://HOST:PORT" (HOST an IPv4 address or a name, resolved once). Throws
// InputError naming `option` when malformed.
TelemetryTarget parse_telemetry_url(const std::string& url, const std::string& option = "--telemetry");

class TelemetrySender final : public TickObserver {
 public:
  // Resolves and connects the UDP socket (throws InputError naming `option`).
  TelemetrySender(const std::string& url, double rate_hz, const std::string& option = "--telemetry");
  ~TelemetrySender() override;
  TelemetrySender(const TelemetrySender&) = delete;
  TelemetrySender& operator=(const TelemetrySender&) = delete;

  void on_tick(const FlightTick& tick) override;
  static constexpr int kMaxCatchUp = 8;  // events sent one by one when several came in one tick

  long sent() const { return sent_; }
  long dropped() const { return dropped_; }  // socket would block
  long errors() const { return errors_; }    // other send failures (e.g. connection refused: nobody listening)
  const std::string& url() const { return url_; }
  // This flight's session (TelemetryFrame::session_id): random, drawn once in the constructor, never 0.
  std::uint64_t session_id() const { return frame_.session_id; }
  double rate_hz() const { return 1.0 / period_s_; }

 private:
  void send_frame();
  std::string url_;
  int fd_ = -1;
  double period_s_;
  double next_t_ = -1e300;
  bool first_ = true;
  std::uint8_t last_state_ = 0, last_fault_ = 0;
  int last_events_ = 0;
  long sent_ = 0, dropped_ = 0, errors_ = 0;
  std::uint32_t sequence_ = 0;
  TelemetryFrame frame_;
  std::array<std::uint8_t, kTelemetryMaxBytes> buf_{};
};

}  // namespace momav::flight
