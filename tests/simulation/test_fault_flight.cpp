// Flights through actuator failures (simulation): each paper trajectory with
// a motor out, or an arm jammed, at a mid-flight time, for every arm. The
// flight software has to notice the failure from the telemetry
// (flight/failure_detector.hpp) and the allocator must carry on without it.
// Each flight is cut 3 s after the failure to keep the suite short.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/rotation.hpp"
#include "simulation/sim_flight.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

struct Outcome {
  Fault fault = Fault::None;
  int detections = 0;
  DetectedFailure first;
  double observable_s = -1;     // arm jam: first tick the set-point left the jammed angle by the threshold
  double max_pos_after_mm = 0;  // from 1 s after the failure to the end
  double max_ori_after_deg = 0;
  double peak_pos_mm = 0;  // from the failure to the end
  double end_s = 0;
};

Outcome fly_with(TrajectoryKind kind, FailureKind fk, int arm, double t_fail) {
  SetpointTrajectoryOptions o;
  o.rest_s = 2.0;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(kind, o)};
  SimFlightOptions opt;
  opt.airframe = test::geometry("momav");
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.max_duration_s = t_fail + 3.0;
  opt.inject.push_back({fk, arm, t_fail, false});
  SimFlight f(opt, sp);
  Outcome out;
  f.run();
  out.fault = f.loop().fault();
  const FailureDetector& d = f.loop().failure_detector();
  out.detections = d.detected_count();
  if (out.detections) out.first = d.detected(0);
  const double thr = d.config().arm_max_error_rad;
  double jam = NAN;
  for (const FlightLogRow& r : f.log().rows()) {
    if (r.t_s >= t_fail && std::isnan(jam)) jam = r.arm_angle_rad[arm];
    if (fk == FailureKind::ArmJam && r.t_s >= t_fail && out.observable_s < 0 &&
        std::abs(r.arm_setpoint_rad[arm] - jam) > thr)
      out.observable_s = r.t_s;
    if (r.t_s >= t_fail) out.peak_pos_mm = std::max(out.peak_pos_mm, double(r.position_error_mm));
    if (r.t_s >= t_fail + 1.0) {
      out.max_pos_after_mm = std::max(out.max_pos_after_mm, double(r.position_error_mm));
      out.max_ori_after_deg = std::max(out.max_ori_after_deg, double(r.orientation_error_deg));
    }
    out.end_s = r.t_s;
  }
  return out;
}

struct Trajectory {
  TrajectoryKind kind;
  double t_fail;  // mid-flight
};
const Trajectory kTrajectories[] = {{TrajectoryKind::OrientationSweep, 27.0},
                                    {TrajectoryKind::PositionSweep, 27.0},
                                    {TrajectoryKind::RollRevolutions, 9.0}};

TEST(FaultFlight, MotorOutMidFlightIsDetectedAndTheFlightGoesOn) {
  for (const Trajectory& tr : kTrajectories) {
    for (int arm = 0; arm < 6; ++arm) {
      const Outcome o = fly_with(tr.kind, FailureKind::MotorOut, arm, tr.t_fail);
      const std::string what = std::string(to_string(tr.kind)) + " motor " + std::to_string(arm);
      EXPECT_EQ(o.fault, Fault::None) << what;
      EXPECT_NEAR(o.end_s, tr.t_fail + 3.0, 0.01) << what;  // flown on to the end
      ASSERT_EQ(o.detections, 1) << what;
      EXPECT_EQ(o.first.kind, FailureKind::MotorOut) << what;
      EXPECT_EQ(o.first.arm, arm) << what;
      EXPECT_GE(o.first.detected_at_s, tr.t_fail) << what;
      EXPECT_LE(o.first.detected_at_s - tr.t_fail, 0.1) << what;
      EXPECT_LT(o.max_pos_after_mm, 60.0) << what;
      EXPECT_LT(o.max_ori_after_deg, 5.0) << what;
      std::printf("%s: detected after %.3f s, peak %.1f mm, after 1 s max %.1f mm / %.2f deg\n", what.c_str(),
                  o.first.detected_at_s - tr.t_fail, o.peak_pos_mm, o.max_pos_after_mm, o.max_ori_after_deg);
    }
  }
}

TEST(FaultFlight, ArmJamMidFlightIsDetectedOnceItMattersAndTheFlightGoesOn) {
  for (const Trajectory& tr : kTrajectories) {
    for (int arm = 0; arm < 6; ++arm) {
      const Outcome o = fly_with(tr.kind, FailureKind::ArmJam, arm, tr.t_fail);
      const std::string what = std::string(to_string(tr.kind)) + " arm " + std::to_string(arm);
      EXPECT_EQ(o.fault, Fault::None) << what;
      EXPECT_NEAR(o.end_s, tr.t_fail + 3.0, 0.01) << what;
      EXPECT_LE(o.detections, 1) << what;
      if (o.detections) {
        EXPECT_EQ(o.first.kind, FailureKind::ArmJam) << what;
        EXPECT_EQ(o.first.arm, arm) << what;
        ASSERT_GE(o.observable_s, 0) << what;
        EXPECT_GE(o.first.detected_at_s, tr.t_fail) << what;
        // Within 0.1 s of the moment the jam shows (the set-point leaves the
        // jammed angle by the threshold); a jam while the arm is not asked to
        // move cannot be seen and changes nothing.
        EXPECT_LE(o.first.detected_at_s - o.observable_s, 0.1) << what;
      } else {
        EXPECT_LT(o.observable_s, 0) << what;  // the jam never showed
      }
      EXPECT_LT(o.max_pos_after_mm, 60.0) << what;
      EXPECT_LT(o.max_ori_after_deg, 8.0) << what;  // measured up to 5.03 deg (orientation sweep, arm 1)
      std::printf("%s: %s, peak %.1f mm, after 1 s max %.1f mm / %.2f deg\n", what.c_str(),
                  o.detections ? ("detected " + std::to_string(o.first.detected_at_s - std::max(tr.t_fail, o.observable_s)) +
                                  " s after it showed")
                                     .c_str()
                               : "never showed",
                  o.peak_pos_mm, o.max_pos_after_mm, o.max_ori_after_deg);
    }
  }
}

TEST(FaultFlight, NoFalseDetectionsOnIntactFlights) {
  for (const Trajectory& tr : kTrajectories) {
    SetpointTrajectoryOptions o;
    o.rest_s = 2.0;
    o.origin_m = Eigen::Vector3d(0, 0, 1);
    TrajectorySetpoints sp{SetpointTrajectory(tr.kind, o)};
    SimFlightOptions opt;
    opt.airframe = test::geometry("momav");
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    SimFlight f(opt, sp);
    f.run();
    EXPECT_EQ(f.loop().fault(), Fault::None);
    EXPECT_EQ(f.loop().failure_detector().detected_count(), 0) << to_string(tr.kind);
  }
}

TEST(FaultFlight, InjectionSpecIsParsedAndChecked) {
  const InjectedFailure f = parse_injected_failure("arm-jam:4@12.5", 6);
  EXPECT_EQ(f.kind, FailureKind::ArmJam);
  EXPECT_EQ(f.arm, 4);
  EXPECT_DOUBLE_EQ(f.at_s, 12.5);
  EXPECT_EQ(parse_injected_failure("motor-out:0@0", 6).kind, FailureKind::MotorOut);
  for (const char* bad : {"motor-out:6@1", "motor:1@1", "motor-out:1", "motor-out:x@1", "arm-jam:1@-2", "arm-jam:1@nan"})
    EXPECT_THROW(parse_injected_failure(bad, 6), InputError) << bad;
}

}  // namespace
}  // namespace momav
