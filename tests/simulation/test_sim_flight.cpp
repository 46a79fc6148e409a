// Closed-loop flights of the paper's trajectories in simulation.
#include <gtest/gtest.h>

#include "simulation/sim_flight.hpp"
#include "core/airframe.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;

namespace {
struct Result {
  ErrorStats pos, ori;
  SingularityPeaks peaks;
  Fault fault;
  double duration;
};
// motor: "" = the airframe's linear constants (the allocator's own model);
// else a fitted motor model, so the simulated thrust differs from what the
// allocator assumes (as on the real drone).
const std::string kFitted = "configs/motors/tmotor_f100_8331.yaml";
Result fly(TrajectoryKind kind, AllocatorKind alloc, const std::string& motor = "") {
  SetpointTrajectoryOptions o;
  o.rest_s = 2.0;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(kind, o)};
  SimFlightOptions opt;
  opt.airframe = test::geometry("momav");
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.allocator = alloc;
  if (!motor.empty()) opt.plant.motor_file = test::repo_dir() + "/" + motor;
  SimFlight f(opt, sp);
  f.run();
  const auto& rows = f.log().rows();
  return {f.log().position_error(), f.log().orientation_error(), f.log().singularity_peaks(), f.loop().fault(),
          rows.back().t_s};
}
}  // namespace

TEST(SimFlight, OrientationSweepDoesAtLeastAsWellAsTheRealDrone) {
  for (const std::string& motor : {std::string(), kFitted}) {
    const Result r = fly(TrajectoryKind::OrientationSweep, AllocatorKind::Sqp, motor);
    EXPECT_EQ(r.fault, Fault::None);
    EXPECT_NEAR(r.duration, 76.0, 0.01);  // 12 moves of 6 s + 2 x 2 s rest, flown to the end
    // Paper: mean orientation error 3.3 deg, mean position error 11.8 mm.
    EXPECT_LE(r.ori.mean, 3.3) << motor;
    EXPECT_LE(r.pos.mean, 11.8) << motor;
    EXPECT_GT(r.pos.samples, 18000);
    std::printf("orientation sweep (%s): %.2f deg, %.2f mm\n", motor.empty() ? "linear motors" : "fitted motors",
                r.ori.mean, r.pos.mean);
  }
}

TEST(SimFlight, PseudoinverseShowsLargerPositionErrorPeaksAtArmSingularities) {
  const Result sqp = fly(TrajectoryKind::OrientationSweep, AllocatorKind::Sqp, kFitted);
  const Result pinv = fly(TrajectoryKind::OrientationSweep, AllocatorKind::Pinv, kFitted);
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
  const Result roll = fly(TrajectoryKind::RollRevolutions, AllocatorKind::Sqp, kFitted);
  EXPECT_EQ(roll.fault, Fault::None);
  EXPECT_NEAR(roll.duration, 11 * 8.0 + 4.0, 0.01);
  // The paper gives no figures for this flight; hold it to the orientation sweep's.
  EXPECT_LE(roll.ori.mean, 3.3);
  EXPECT_LE(roll.pos.mean, 20.0);
}

TEST(SimPoseSource, LatencyDelaysByWholeTicksAndNoiseHasItsSigma) {
  const Airframe af = load_airframe(test::geometry("momav"));
  plant::MomavPlant plant(af, hw::load_hardware_config(test::repo_dir() + "/configs/hardware/momav.yaml"));
  SimPoseOptions o;
  o.latency_ticks = 3;
  SimPoseSource delayed(plant, o);
  std::vector<double> z;
  PoseSample s;
  for (int k = 0; k < 10; ++k) {
    z.push_back(plant.state().position_m.z());
    ASSERT_TRUE(delayed.poll(s));
    if (k >= 3) {
      EXPECT_DOUBLE_EQ(s.position_m.z(), z[std::size_t(k - 3)]) << k;
    }
    plant.advance(0.004);  // free fall: z changes every tick
  }
  SimPoseOptions n;
  n.noise_position_m = 0.002;
  SimPoseSource noisy(plant, n);
  double sum = 0, sum2 = 0;
  const double z0 = plant.state().position_m.z();
  const int N = 4000;
  for (int k = 0; k < N; ++k) {
    noisy.poll(s);
    const double e = s.position_m.z() - z0;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / N, 0.0, 4 * 0.002 / std::sqrt(double(N)));
  EXPECT_NEAR(std::sqrt(sum2 / N), 0.002, 0.0002);
}
