// The radio link state the telemetry and the flight log report, from the
// receiver's frames as RemoteInput sees them (the rules of radio_link_state.hpp).
#include <gtest/gtest.h>

#include "flight/operator/radio_link_state.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
RadioFrame frame(double v, bool lost = false, bool failsafe = false) {
  RadioFrame f;
  f.value.fill(v);
  f.frame_lost = lost;
  f.failsafe = failsafe;
  return f;
}
}  // namespace

TEST(RadioLinkState, FollowsFramesLostFramesFailsafeAndTimeout) {
  RemoteConfig c;  // link_timeout_s 0.1
  RemoteInput in(c);
  EXPECT_EQ(radio_link_state(in, 0.0), TelemetryRadioLink::TimedOut);  // nothing received yet
  in.on_frame(1.0, frame(0.5));
  EXPECT_EQ(radio_link_state(in, 1.0), TelemetryRadioLink::Ok);
  EXPECT_EQ(radio_link_state(in, 1.0 + c.link_timeout_s), TelemetryRadioLink::Ok);
  // A frame the receiver marks lost: the link holds (values held) until the time-out.
  in.on_frame(1.014, frame(0.7, true));
  EXPECT_EQ(radio_link_state(in, 1.02), TelemetryRadioLink::FrameLost);
  EXPECT_EQ(radio_link_state(in, 1.0 + c.link_timeout_s + 0.002), TelemetryRadioLink::TimedOut);
  // A good frame brings it back.
  in.on_frame(1.2, frame(0.5));
  EXPECT_EQ(radio_link_state(in, 1.2), TelemetryRadioLink::Ok);
  // The failsafe flag ends the link at once, whatever the time.
  in.on_frame(1.214, frame(0.5, false, true));
  EXPECT_EQ(radio_link_state(in, 1.214), TelemetryRadioLink::Failsafe);
  in.on_frame(1.228, frame(0.5));
  EXPECT_EQ(radio_link_state(in, 1.228), TelemetryRadioLink::Ok);
  EXPECT_EQ(std::string(to_string(radio_link_state(in, 5.0))), "timed_out");
}
