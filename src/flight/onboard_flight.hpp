#pragma once
// A flight of the real drone: the vehicle stack (vehicle_stack.hpp) on the
// Linux I2C bus, the pose from motion capture, the operator at a transmitter
// (or, without one, typing arm / disarm on stdin), ticked at a fixed rate by
// the steady clock until the flight ends or the time limit.
#include <memory>
#include <string>

#include "flight/operator/remote_config.hpp"
#include "flight/operator/remote_radio.hpp"
#include "flight/pose_input/pose_input.hpp"
#include "flight/vehicle_stack.hpp"
#include "hardware/linux_i2c_bus.hpp"

namespace momav::flight {

// Time a flight has after its time limit to land before the motors stop.
inline constexpr double kOnboardLandingBudgetS = 30.0;

// One line typed on stdin (without a transmitter): a whole word, any case, spaces around allowed.
enum class StdinCommand { None, Arm, Disarm, Land, Unknown };
StdinCommand parse_stdin_command(const char* line, std::size_t n);

struct OnboardFlightOptions {
  std::string bus;            // I2C adapter, e.g. /dev/i2c-8
  std::string airframe_path;  // resolved paths
  std::string hardware_path;
  VehicleStackOptions stack;  // remote and radio are set here from `remote_device`
  PoseInputOptions pose;
  double time_limit_s = 0;    // > 0
  std::string remote_device;  // receiver's serial device (SBUS or CRSF); empty: no transmitter (stdin arming)
  RemoteConfig remote;        // used with remote_device
  std::string remote_log;     // with remote_device: record the receiver's raw bytes here (a radio byte log)
};

class OnboardFlight {
 public:
  // Opens the bus, the pose source and the transmitter (InputError when one
  // cannot be opened); `setpoints` must outlive the flight.
  OnboardFlight(const OnboardFlightOptions& options, const SetpointSource& setpoints);
  ~OnboardFlight();
  // Probes the boards and flies until the loop ends or the time limit; then
  // throttle 0. Returns false when the boards did not answer (nothing flew).
  bool run();

  FlightLoop& loop() { return stack_->loop(); }
  FlightLog& log() { return log_; }
  OperatorLogic* operator_logic() { return stack_->operator_logic(); }
  const core::AirframeFile& airframe_file() const { return stack_->airframe_file(); }
  double elapsed_s() const;

 private:
  void poll_stdin();

  OnboardFlightOptions o_;
  hw::HardwareConfig hw_;
  std::unique_ptr<hw::LinuxI2cBus> bus_;
  std::unique_ptr<hw::MomavLink> link_;
  std::unique_ptr<PoseSource> pose_;
  std::unique_ptr<SerialRadio> radio_;
  FlightLog log_;
  std::unique_ptr<VehicleStack> stack_;
  double t0_ = 0;
  char line_[32] = {};
  std::size_t line_len_ = 0;
  bool stdin_closed_ = false;
};

}  // namespace momav::flight
