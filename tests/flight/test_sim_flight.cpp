// Closed-loop flights of the paper's trajectories in simulation.
#include <gtest/gtest.h>

#include "flight/sim_flight.hpp"
#include "test_support.hpp"

using namespace momav;

namespace {
struct Result {
  ErrorStats pos, ori;
  SingularityPeaks peaks;
  Fault fault;
  double duration;
};
Result fly(TrajectoryKind kind, AllocatorKind alloc) {
  SetpointTrajectoryOptions o;
  o.rest_s = 2.0;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(kind, o)};
  SimFlightOptions opt;
  opt.airframe = test::geometry("momav");
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.allocator = alloc;
  SimFlight f(opt, sp);
  f.run();
  const auto& rows = f.log().rows();
  return {f.log().position_error(), f.log().orientation_error(), f.log().singularity_peaks(), f.loop().fault(),
          rows.back().t_s};
}
}  // namespace

TEST(SimFlight, OrientationSweepDoesAtLeastAsWellAsTheRealDrone) {
  const Result r = fly(TrajectoryKind::OrientationSweep, AllocatorKind::Sqp);
  EXPECT_EQ(r.fault, Fault::None);
  EXPECT_NEAR(r.duration, 76.0, 0.01);  // 12 moves of 6 s + 2 x 2 s rest, flown to the end
  // Paper: mean orientation error 3.3 deg, mean position error 11.8 mm.
  EXPECT_LE(r.ori.mean, 3.3);
  EXPECT_LE(r.pos.mean, 11.8);
  EXPECT_GT(r.pos.samples, 18000);
}

TEST(SimFlight, PseudoinverseShowsLargerPositionErrorPeaksAtArmSingularities) {
  const Result sqp = fly(TrajectoryKind::OrientationSweep, AllocatorKind::Sqp);
  const Result pinv = fly(TrajectoryKind::OrientationSweep, AllocatorKind::Pinv);
  EXPECT_EQ(pinv.fault, Fault::None);
  // The paper saw singularities at four moments of this flight (s 15, 21, 51, 57).
  EXPECT_GE(sqp.peaks.count, 2);
  EXPECT_EQ(sqp.peaks.count, pinv.peaks.count);
  std::printf("singularity peaks: sqp %.2f mm, pinv %.2f mm over %d instances\n", sqp.peaks.mean_peak_mm,
              pinv.peaks.mean_peak_mm, pinv.peaks.count);
  EXPECT_GT(pinv.peaks.mean_peak_mm, 1.5 * sqp.peaks.mean_peak_mm);
}

TEST(SimFlight, PositionSweepAndRollRevolutionsAreFlown) {
  const Result pos = fly(TrajectoryKind::PositionSweep, AllocatorKind::Sqp);
  EXPECT_EQ(pos.fault, Fault::None);
  EXPECT_NEAR(pos.duration, 76.0, 0.01);
  EXPECT_LE(pos.ori.mean, 2.1);  // paper: 2.1 deg, 6.6 mm
  EXPECT_LE(pos.pos.mean, 6.6);
  const Result roll = fly(TrajectoryKind::RollRevolutions, AllocatorKind::Sqp);
  EXPECT_EQ(roll.fault, Fault::None);
  EXPECT_NEAR(roll.duration, 11 * 8.0 + 4.0, 0.01);
  EXPECT_LE(roll.ori.mean, 3.3);
  EXPECT_LE(roll.pos.mean, 11.8);
}
