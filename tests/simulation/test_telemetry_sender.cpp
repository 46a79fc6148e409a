// The telemetry sender hooked into a simulated flight: what arrives on a
// loopback socket is the flight log's rows (same time, same values), at the
// set rate plus one datagram per event; the loop never allocates for it and
// never stalls when nobody reads or nobody listens.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <sys/socket.h>

#include "simulation/sim_flight.hpp"
#include "flight/telemetry/telemetry_sender.hpp"
#include "flight/pose_input/udp_socket.hpp"
#include "heap_counter.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::simulation;

namespace {

struct HoldFlight {
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, [] {
    SetpointTrajectoryOptions o;
    o.rest_s = 1.0;
    o.origin_m = Eigen::Vector3d(0, 0, 1);
    return o;
  }())};
  SimFlightOptions opt;
  std::unique_ptr<SimFlight> f;
  HoldFlight() {
    opt.airframe = test::geometry("momav");
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    f = std::make_unique<SimFlight>(opt, sp);
  }
};

}  // namespace

TEST(TelemetryUrl, ParsesAndRejects) {
  const TelemetryTarget t = parse_telemetry_url("udp://192.168.1.20:9870");
  EXPECT_EQ(t.host, "192.168.1.20");
  EXPECT_EQ(t.port, 9870);
  EXPECT_EQ(parse_telemetry_url("udp://localhost:1").host, "localhost");
  for (const char* bad : {"", "192.168.1.20:9870", "tcp://h:1", "udp://h", "udp://:5", "udp://h:", "udp://h:0",
                          "udp://h:65536", "udp://h:12a", "udp://h:-1"})
    EXPECT_THROW(parse_telemetry_url(bad), InputError) << bad;
  EXPECT_THROW(TelemetrySender("udp://127.0.0.1:9", 0.0), InputError);
  EXPECT_THROW(TelemetrySender("udp://no-such-host.invalid:9", 50.0), InputError);
}

TEST(TelemetrySender, StreamsTheFlightLogRowsAtTheSetRate) {
  UdpReceiver rx("test", "127.0.0.1", 0);
  // Enough receive buffer for the whole (fast) flight: ~2.2 s at 50 Hz + events.
  HoldFlight fl;
  TelemetrySender tx("udp://127.0.0.1:" + std::to_string(rx.port()), 50.0);
  fl.f->loop().set_tick_observer(&tx);
  std::vector<TelemetryFrame> got;
  std::uint8_t buf[1024];
  auto drain = [&] {
    int n;
    while ((n = rx.receive(buf, sizeof buf)) >= 0) {
      const TelemetryDecoded d = decode_telemetry(buf, std::size_t(n));
      ASSERT_TRUE(d.ok()) << to_string(d.error);
      got.push_back(d.frame);
    }
  };
  fl.f->run([&](double) { drain(); });
  drain();
  const auto& rows = fl.f->log().rows();
  ASSERT_GT(rows.size(), 400u);
  const double duration = rows.back().t_s - rows.front().t_s;
  EXPECT_EQ(tx.sent(), long(got.size()));
  EXPECT_EQ(tx.dropped(), 0);
  EXPECT_EQ(tx.errors(), 0);
  // 50 Hz of flight time, plus at most one datagram per event / state change.
  const int events = fl.f->log().events();
  EXPECT_GE(long(got.size()), long(std::floor(duration * 50.0)));
  EXPECT_LE(long(got.size()), long(std::ceil(duration * 50.0)) + 1 + 2 * events);
  std::map<double, const FlightLogRow*> by_t;
  for (const auto& r : rows) by_t[r.t_s] = &r;
  std::uint32_t seq = 0;
  for (const TelemetryFrame& f : got) {
    EXPECT_EQ(f.sequence, ++seq);
    const auto it = by_t.find(f.t_s);
    ASSERT_NE(it, by_t.end()) << f.t_s;
    const FlightLogRow& r = *it->second;
    EXPECT_EQ(f.arm_state, r.state);
    EXPECT_EQ(f.position_m, r.position_m);
    EXPECT_EQ(f.orientation_wxyz, r.orientation_wxyz);
    EXPECT_EQ(f.setpoint_position_m, r.setpoint_position_m);
    EXPECT_EQ(f.throttle, r.throttle);
    EXPECT_EQ(f.arm_angle_rad, r.arm_angle_rad);
    EXPECT_EQ(f.arm_setpoint_rad, r.arm_setpoint_rad);
    EXPECT_EQ(f.force_world_N, r.force_world_N);
    EXPECT_EQ(f.voltage_V, r.voltage_V);
    EXPECT_EQ(f.current_A, r.current_A);
    EXPECT_EQ(f.rpm, r.rpm);
    EXPECT_EQ(f.position_error_mm, r.position_error_mm);
    EXPECT_EQ(f.iterations, r.iterations);
  }
  // Every event of the flight was carried by some datagram, in order.
  ASSERT_GT(events, 1);
  for (int k = 0; k < events; ++k) {
    bool seen = false;
    for (const TelemetryFrame& f : got)
      if (f.event_count == k + 1 && std::strcmp(f.last_event.data(), fl.f->log().event_text(k)) == 0) seen = true;
    EXPECT_TRUE(seen) << fl.f->log().event_text(k);
  }
  EXPECT_EQ(got.back().arm_state, std::uint8_t(ArmState::Disarmed));
}

TEST(TelemetrySender, NoHeapAllocationInsideTheLoop) {
  UdpReceiver rx("test", "127.0.0.1", 0);
  HoldFlight fl;
  TelemetrySender tx("udp://127.0.0.1:" + std::to_string(rx.port()), 250.0);
  fl.f->loop().set_tick_observer(&tx);
  long at1 = -1, at2 = -1;
  fl.f->run([&](double t) {
    if (at1 < 0 && t >= 0.5) at1 = test::heap_allocations();
    if (at2 < 0 && t >= 1.4) at2 = test::heap_allocations();
  });
  ASSERT_GE(at1, 0);
  EXPECT_EQ(at2 - at1, 0);
  EXPECT_GT(tx.sent(), 200);
}

TEST(TelemetrySender, NeverStallsTheLoopWhenNobodyReadsOrListens) {
  // A receiver that never reads (its buffer fills) and a port nobody listens on:
  // the flight is the same as without telemetry and every send is accounted for.
  HoldFlight ref;
  ref.f->run();
  for (int variant = 0; variant < 2; ++variant) {
    HoldFlight fl;
    std::unique_ptr<UdpReceiver> rx;
    int port;
    if (variant == 0) {
      rx = std::make_unique<UdpReceiver>("test", "127.0.0.1", 0);
      port = rx->port();
    } else {
      UdpReceiver closed("test", "127.0.0.1", 0);
      port = closed.port();  // closed again at the end of this block
    }
    TelemetrySender tx("udp://127.0.0.1:" + std::to_string(port), 1000.0);  // every tick
    fl.f->loop().set_tick_observer(&tx);
    fl.f->run();
    const auto& a = ref.f->log().rows();
    const auto& b = fl.f->log().rows();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].throttle, b[k].throttle) << k;
    // One datagram per tick, plus one for the start-up event that came before the first tick.
    EXPECT_EQ(tx.sent() + tx.dropped() + tx.errors(), long(b.size()) + 1);
    if (variant == 1) {
      EXPECT_GT(tx.errors(), 0);  // connection refused (ICMP port unreachable)
    }
  }
}
