#pragma once
// A receiver's byte log replayed as the transmitter of a simulated flight
// (`momav fly --sim --remote-replay FILE`): the bytes of the remote file's
// protocol go through the same decoder and RemoteInput as a live receiver's.
//
// Pacing: by the frames' rate. A byte log has no time stamps, so the k-th
// channel frame (k = 0, 1, ...) and every byte before it arrive at
// t = k * frame_period_s on the simulation clock (the remote file's
// `frame_period_s`: SBUS 14 ms, the ExpressLRS file 10 ms). Pacing by the
// byte rate instead would squeeze the frames together: a receiver sends in
// bursts with the line idle between them (CRSF at 420000 baud carries a
// 26-byte frame in 0.6 ms). What the receiver signalled (SBUS failsafe and
// frame-lost flags, CRSF link quality 0) replays as recorded; a silence on
// the line during the recording does not (it left no bytes). After the last
// frame the link times out.
#include <cstdint>
#include <string>
#include <vector>

#include "flight/operator/remote_radio.hpp"

namespace momav::flight {

class ReplayRadio final : public RadioSource {
 public:
  // `bytes`: the byte log (hardware/radio_byte_log.hpp: read_radio_byte_log);
  // InputError naming `source` when it holds no channel frame of c.protocol.
  ReplayRadio(std::vector<std::uint8_t> bytes, const RemoteConfig& c, const std::string& source);
  void poll(double now_s, RemoteInput& in) override;
  const char* name() const override { return "replay"; }
  long frames() const { return long(frame_end_.size()); }
  // When the last channel frame arrives.
  double end_s() const { return frames() > 0 ? double(frames() - 1) * period_ : 0.0; }
  long delivered() const { return next_; }
  const hw::RadioStreamDecoder& decoder() const { return stream_.decoder(); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::vector<std::size_t> frame_end_;  // offset just after each channel frame
  double period_;
  ReceiverStream stream_;
  long next_ = 0;
  std::size_t fed_ = 0;
};

}  // namespace momav::flight
