#pragma once
// The radio link state reported in the telemetry stream and the flight log
// (TelemetryRadioLink, flight/telemetry/telemetry_codec.hpp), from what the operator
// logic's RemoteInput knows at time `now_s`:
//   failsafe    the latest frame carried the receiver's failsafe flag;
//   no_link_quality  the receiver's latest link statistics (CRSF) report
//               link quality 0;
//   timed_out   no valid frame within link_timeout_s (also before the first one);
//   frame_lost  the link holds, but the latest frame was marked "frame lost"
//               (channel values are held from the last good frame);
//   ok          otherwise.
// not_used (no transmitter in this setup) is the caller's case: no RemoteInput.
#include "flight/operator/remote_input.hpp"
#include "flight/telemetry/telemetry_codec.hpp"

namespace momav::flight {

TelemetryRadioLink radio_link_state(const RemoteInput& in, double now_s);

}  // namespace momav::flight
