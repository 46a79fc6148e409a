#pragma once
// A scripted transmitter (flight/operator/remote_script.hpp) as the drone
// hears it: a receiver that turns the script's channel values into the bytes
// of the remote file's protocol (SBUS: 25-byte frames; CRSF: RC-channel
// frames) every frame_period_s, fed through the same decoder as a receiver on
// a serial port (flight/operator/remote_radio.hpp: ReceiverStream). Radio
// faults enter in those bytes (simulation/fault_injection.hpp):
// - a lost link (the script's link 0, or `radio-loss:S`): an SBUS receiver
//   goes on sending frames with the last values held and the frame-lost flag
//   set, and with the failsafe flag as well once the link has been gone for
//   kSbusFailsafeAfterS (a FrSky receiver set to its failsafe flag; assumed
//   timing); a CRSF receiver (ExpressLRS, failsafe "no pulses") sends nothing;
// - `radio-channel:CH=V:S`: channel CH carries V (normalised) for S s, as a
//   stuck switch or a mis-set mix would.
// No allocation after construction.
#include <array>

#include "flight/operator/remote_radio.hpp"
#include "flight/operator/remote_script.hpp"
#include "simulation/fault_injection.hpp"

namespace momav::simulation {

class SimReceiver final : public flight::RadioSource {
 public:
  static constexpr int kMaxFaults = 16;
  static constexpr double kSbusFailsafeAfterS = 1.0;
  // Both must outlive the receiver.
  SimReceiver(const flight::RemoteScript& script, const flight::RemoteConfig& c);
  // A radio-loss or radio-channel injection; false when it is another kind or kMaxFaults are given.
  bool add_fault(const Injection& f);
  void poll(double now_s, flight::RemoteInput& in) override;
  const char* name() const override { return "sim-receiver"; }
  long frames_sent() const { return frames_; }
  long bytes_sent() const { return bytes_; }
  const hw::RadioStreamDecoder& decoder() const { return stream_.decoder(); }

 private:
  void send(double now_s, flight::RemoteInput& in, const std::array<double, 16>& value, bool frame_lost, bool failsafe);
  const flight::RemoteScript& s_;
  const flight::RemoteConfig& c_;
  flight::ReceiverStream stream_;
  std::array<Injection, kMaxFaults> faults_{};
  int n_faults_ = 0;
  std::size_t row_ = 0;
  double next_frame_t_ = -1e9;
  double lost_since_ = -1;  // when the link went (-1: up)
  std::array<double, 16> held_{};
  long frames_ = 0, bytes_ = 0;
};

}  // namespace momav::simulation
