#pragma once
// What happened in a flight, for `momav fly --json`: arming rejections,
// arming time, take-off, the highest point, landing, link losses and the
// failsafe that ran. flight_outcome() estimates take-off and touchdown from
// the logged pose (the real drone: motion capture): take-off = the height
// 0.05 m above the arming height, touchdown = back within 0.02 m of it, its
// speed the slope of a line fitted to the motion-capture heights of the last
// 0.1 s before it (descent_speed_before). The simulator replaces them with the
// contact model's ground truth (SimFlight::outcome).
//
// The outcome (classify_outcome, thresholds in OutcomeThresholds), the first
// that applies:
//   crashed         ground contact faster than touchdown_speed_m_s, or the
//                   motors stopped (disarm, fault, end) higher than
//                   cut_height_m over the arming height, or (with the
//                   airframe's ground geometry, core/ground_geometry.hpp) the
//                   drone down on something other than its legs while armed,
//                   from the pose for at least ground_hold_s: tipped (some
//                   part of the frame within ground_tolerance_m of the
//                   ground, which is the legs' rest depth below the arming
//                   height, while the vertical through the centre of mass
//                   misses the legs' support polygon: beyond the tip-over
//                   angle) or sunk (the body origin more than sunk_m below
//                   its rest height: the legs are not under it). Rows of the
//                   open-loop stale-pose descent (error columns 0) are
//                   predictions, not measurements, and are not judged;
//   lost_control    position error beyond position_error_m or orientation
//                   error beyond orientation_error_deg for longer than
//                   error_hold_s while armed; or a pose back during the
//                   stale-pose descent that far from the open-loop
//                   prediction, after a blind time T long enough that a drift
//                   growing with the square of the time, E (t / T)^2 to the
//                   error E found on return, was beyond the bound b for more
//                   than error_hold_s: T (1 - sqrt(b / E)) (the drone was out
//                   of control while nobody could see it);
//   aborted         a signal ended the flight;
//   failsafe_landed a failsafe ran (fault, link-loss landing, failure landing)
//                   and the drone is down intact;
//   completed       the set-points were flown to their end;
//   landed          otherwise (the time limit's landing, the operator's).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/ground_geometry.hpp"

namespace momav::flight {

class FlightLog;
class FlightLoop;
class OperatorLogic;

struct FlightOutcome {
  struct Rejection {
    double t_s = 0;
    std::string reason, detail;
  };
  std::vector<Rejection> arming_rejections;
  std::optional<double> armed_at_s, takeoff_at_s, touchdown_speed_m_s;
  double max_height_m = 0;  // highest body-origin z (world; 0 = resting on the ground)
  bool landed = false;
  int link_losses = 0;
  int wrench_rejections = 0;
  std::optional<std::string> failsafe;  // link_loss_land, link_loss_cut, or a fault's name
  // Facts for the outcome.
  bool completed = false;       // the set-point source was flown to its end
  bool interrupted = false;     // a signal ended the flight
  bool failure_landing = false;  // landed after a detected actuator failure
  // Poses the loop rejected (pose_input/pose_gate.hpp): non_finite, outside_volume, not_advancing, jump.
  long pose_rejected[4] = {0, 0, 0, 0};
  // Evidence and outcome (classify_outcome).
  double max_position_error_m = 0, max_orientation_error_deg = 0;
  std::optional<double> impact_speed_m_s;   // fastest ground contact after take-off while armed
  std::optional<double> cut_height_m;       // height over the arming height where the motors stopped last
  std::optional<double> down_off_legs_at_s;  // first time the drone was down tipped over or sunk (armed)
  std::string down_off_legs;                 // "tipped" or "sunk" (empty: never)
  // The largest pose back during a stale-pose descent against its prediction (FlightLoop::blind_return).
  std::optional<double> blind_s, blind_position_error_m, blind_orientation_error_deg;
  std::string outcome;  // completed | landed | failsafe_landed | crashed | lost_control | aborted
};

struct OutcomeThresholds {
  double touchdown_speed_m_s = 0.5;
  double cut_height_m = 0.2;
  double position_error_m = 0.5;
  double orientation_error_deg = 30.0;
  double error_hold_s = 0.5;
  // The ground rule (above); without a geometry it is not applied. It takes the arming height for
  // the rest height on the legs: a flight armed in the air (simulated hover starts) must not use it.
  std::optional<core::GroundGeometry> ground;
  std::vector<Eigen::Vector3d> motors_m;  // the arms' positions (body frame)
  double ground_tolerance_m = 0.01, sunk_m = 0.05, ground_hold_s = 0.1;
};
// The thresholds above with the airframe's ground geometry (its ground_contact: section and arms).
OutcomeThresholds outcome_thresholds(const core::AirframeFile& file);

struct FlightLogRow;
// Vertical speed (m/s, >= 0) at row k: the least-squares slope of z over the
// rows of the `window_s` before it that carry a new pose (a row repeats the
// last pose until the next frame). Motion capture is slower than the loop
// (120 Hz vs 250 Hz): a difference over a few rows spans one or two frames
// and is off by up to 2x; the fit over ~12 frames (1 mm noise: about 0.01 m/s) is not.
// nullopt without rows.
std::optional<double> descent_speed_before(const std::vector<FlightLogRow>& rows, std::size_t k,
                                           double window_s = 0.1);

// Ends in classify_outcome().
FlightOutcome flight_outcome(const FlightLog& log, const FlightLoop& loop, const OperatorLogic* op,
                             const OutcomeThresholds& t = {});
// Sets the evidence and `outcome` from the log and the facts above (call again after changing them).
void classify_outcome(FlightOutcome& r, const FlightLog& log, const OutcomeThresholds& t = {});
// 0 for completed and landed, 4 for crashed and lost_control, 130 for aborted, 3 for failsafe_landed.
int outcome_exit_status(const std::string& outcome);

}  // namespace momav::flight
