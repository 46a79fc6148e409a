// The real drone's tick schedule (flight/tick_pacer.hpp) on a clock the test
// moves by hand: deadlines every 1/rate, an overrun is a tick ending after the
// next deadline (by how much), and more than a period late restarts the schedule.
#include <gtest/gtest.h>

#include "flight/tick_pacer.hpp"

using namespace momav;
using namespace momav::flight;
using clk = TickPacer::clock;
using std::chrono::microseconds;

TEST(TickPacer, DeadlinesEveryPeriodAndOverrunsByTheirLateness) {
  const clk::time_point t0{};
  TickPacer p(250.0, t0);
  double late = -1;
  // On time: a tick of 100 us, the next deadline 4 ms after the first.
  EXPECT_EQ(p.next(t0 + microseconds(100), late), t0 + microseconds(4000));
  EXPECT_EQ(late, 0.0);
  // Ending exactly at the deadline is not late.
  EXPECT_EQ(p.next(t0 + microseconds(8000), late), t0 + microseconds(8000));
  EXPECT_EQ(late, 0.0);
  // Ending 1.5 ms after the next deadline (12 ms): an overrun of 1.5 ms; the schedule keeps its phase.
  EXPECT_EQ(p.next(t0 + microseconds(13500), late), t0 + microseconds(12000));
  EXPECT_NEAR(late, 1.5e-3, 1e-9);
  EXPECT_EQ(p.next(t0 + microseconds(13600), late), t0 + microseconds(16000));
  EXPECT_EQ(late, 0.0);
  // 10 ms late (more than a period): the next tick at once, the schedule from then on.
  EXPECT_EQ(p.next(t0 + microseconds(30000), late), t0 + microseconds(30000));
  EXPECT_NEAR(late, 10e-3, 1e-9);
  EXPECT_EQ(p.next(t0 + microseconds(30100), late), t0 + microseconds(34000));
  EXPECT_EQ(late, 0.0);
}
