#include "flight/operator/radio_link_state.hpp"

namespace momav::flight {

TelemetryRadioLink radio_link_state(const RemoteInput& in, double now_s) {
  if (in.receiver_failsafe()) return TelemetryRadioLink::Failsafe;
  if (in.link_quality_zero()) return TelemetryRadioLink::NoLinkQuality;
  if (!in.link_ok(now_s)) return TelemetryRadioLink::TimedOut;
  if (in.last_frame_lost()) return TelemetryRadioLink::FrameLost;
  return TelemetryRadioLink::Ok;
}

}  // namespace momav::flight
