// Tick overruns of a flight paced in real time (not --fast): a tick that ends
// after the next tick's deadline is counted, in the log's tick_overruns
// column and FlightLog::tick_overruns(), and the first one is an event.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "simulation/sim_flight.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::simulation;

namespace {

// Stalls the loop once, inside the tick, for `stall_s` at flight time `at_s`.
struct Staller final : TickObserver {
  double at_s, stall_s;
  bool done = false;
  Staller(double at, double stall) : at_s(at), stall_s(stall) {}
  void on_tick(const FlightTick& t) override {
    if (done || t.row.t_s < at_s) return;
    done = true;
    std::this_thread::sleep_for(std::chrono::duration<double>(stall_s));
  }
};

// Hovering at (0, 0, 1) m for `duration_s`, paced in real time or --fast.
struct HoldFlight {
  TrajectorySetpoints sp;
  SimFlightOptions o;
  std::unique_ptr<SimFlight> f;
  HoldFlight(bool fast, double duration_s) : sp(SetpointTrajectory(TrajectoryKind::Hold, options())) {
    o.airframe = test::geometry("momav");
    o.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    o.fast = fast;
    o.max_duration_s = duration_s;
    f = std::make_unique<SimFlight>(o, sp);
  }
  static SetpointTrajectoryOptions options() {
    SetpointTrajectoryOptions to;
    to.rest_s = 0.5;
    to.origin_m = Eigen::Vector3d(0, 0, 1);
    return to;
  }
};

}  // namespace

TEST(TickOverruns, AStalledTickOfAPacedFlightIsCountedInTheLog) {
  HoldFlight h(false, 1.0);  // paced: each tick has a deadline on the wall clock
  SimFlight& f = *h.f;
  // A 22 ms stall at 250 Hz: the stalled tick and the ticks run at once after it end after their next
  // deadline while they are behind: floor(22 / 4) = 5 overruns (k ends 22 ms after its start, past
  // the deadlines at 4, 8, 12, 16 and 20 ms of ticks k+1..k+5; tick k+5 then ends before 24 ms).
  Staller stall(0.6, 0.022);
  f.loop().set_tick_observer(&stall);
  f.run();
  ASSERT_TRUE(stall.done);
  const auto& rows = f.log().rows();
  std::size_t k = 0;
  while (k < rows.size() && rows[k].t_s < 0.6 - 1e-9) ++k;
  ASSERT_LT(k + 6, rows.size());
  const long before = k > 0 ? long(rows[k - 1].tick_overruns) : 0;
  // The stalled tick's own row is appended after its observer ran, before the pacing counted it.
  const long across = long(rows[k + 6].tick_overruns) - before;
  EXPECT_GE(across, 5);
  EXPECT_LE(across, 6);  // at most one more from this shared machine's scheduling
  EXPECT_GE(f.log().tick_overruns(), 5);
  EXPECT_GE(f.log().max_overrun_s(), 0.022 - 0.004 - 1e-3);  // the stalled tick: 18 ms after the next deadline
  EXPECT_LE(f.log().max_overrun_s(), 0.022 + 0.010);
  bool event = false;
  for (int e = 0; e < f.log().events(); ++e) event |= std::strstr(f.log().event_text(e), "tick overrun") != nullptr;
  EXPECT_TRUE(event);
  // The count only grows, row by row.
  for (std::size_t r = 1; r < rows.size(); ++r) ASSERT_GE(rows[r].tick_overruns, rows[r - 1].tick_overruns);
}

// With --fast there are no deadlines: nothing is counted, however slow a tick.
TEST(TickOverruns, AFastFlightHasNoDeadlines) {
  HoldFlight h(true, 0.5);
  SimFlight& f = *h.f;
  Staller stall(0.1, 0.02);
  f.loop().set_tick_observer(&stall);
  f.run();
  EXPECT_TRUE(stall.done);
  EXPECT_EQ(f.log().tick_overruns(), 0);
}
