// Transmitter input: the two-speed smoothing recurrence, the link time-out,
// the receiver's failsafe and frame-lost flags, the scripted transmitter.
#include <gtest/gtest.h>

#include <cmath>

#include "flight/operator/remote_script.hpp"
#include "io/errors.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
RadioFrame frame(double v) {
  RadioFrame f;
  f.value.fill(v);
  return f;
}
std::string header() {
  std::string h = "t_s";
  for (int k = 0; k < 16; ++k) h += ",ch" + std::to_string(k);
  return h + ",link\n";
}
std::string row(double t, double v, int link) {
  std::string r = std::to_string(t);
  for (int k = 0; k < 16; ++k) r += "," + std::to_string(v);
  return r + "," + std::to_string(link) + "\n";
}
}  // namespace

TEST(RemoteInput, TwoSpeedSmoothingAsTheReference) {
  RemoteConfig c;
  RemoteInput in(c);
  in.on_frame(0.0, frame(0.2));
  EXPECT_DOUBLE_EQ(in.channel(3), 0.2);  // the first frame starts the filter
  // A step to 0.8: |e| > 0.002, so filtered += 0.2 e per frame until within 0.002, then 0.02 e.
  double f = 0.2;
  for (int k = 1; k < 60; ++k) {
    in.on_frame(0.01 * k, frame(0.8));
    const double e = 0.8 - f;
    f += (std::abs(e) > 0.002 ? 0.20 : 0.02) * e;
    EXPECT_NEAR(in.channel(3), f, 1e-15) << k;
  }
  // After 27 fast steps the error 0.6 * 0.8^n is below 0.002 (n = 26: 0.00181).
  EXPECT_LT(std::abs(in.channel(3) - 0.8), 0.002);
}

TEST(RemoteInput, LinkTimeoutFailsafeAndLostFrames) {
  RemoteConfig c;
  RemoteInput in(c);
  EXPECT_FALSE(in.link_ok(0.0));
  in.on_frame(1.0, frame(0.5));
  EXPECT_TRUE(in.link_ok(1.0));
  EXPECT_TRUE(in.link_ok(1.1));    // 0.1 s time-out
  EXPECT_FALSE(in.link_ok(1.101));
  // Frames marked lost carry held values: they do not refresh the link or the values.
  RadioFrame lost = frame(0.9);
  lost.frame_lost = true;
  in.on_frame(1.05, lost);
  EXPECT_FALSE(in.link_ok(1.12));
  EXPECT_DOUBLE_EQ(in.channel(0), 0.5);
  in.on_frame(1.2, frame(0.5));
  EXPECT_TRUE(in.link_ok(1.2));
  // The receiver's failsafe flag ends the link at once.
  RadioFrame fs = frame(0.5);
  fs.failsafe = true;
  in.on_frame(1.21, fs);
  EXPECT_FALSE(in.link_ok(1.21));
  in.on_frame(1.22, frame(0.5));
  EXPECT_TRUE(in.link_ok(1.22));
}

TEST(RemoteScript, ParsesAndHoldsValuesFramesWhileTheLinkIsUp) {
  const RemoteScript s = parse_remote_script(header() + row(0, 0.5, 1) + row(1, 0.7, 0) + row(2, 0.25, 1), "s.csv");
  ASSERT_EQ(s.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(s.end_s(), 2.0);
  RemoteConfig c;
  RemoteInput in(c);
  ScriptedRadio radio(s, 0.014);
  long frames_before_1s = 0, frames_link_down = 0;
  for (int k = 0; k <= 750; ++k) {  // 250 Hz for 3 s
    const double t = k * 0.004;
    const long before = in.frames();
    radio.poll(t, in);
    if (t < 1.0) frames_before_1s = in.frames();
    if (t >= 1.0 && t < 2.0) frames_link_down += in.frames() - before;
  }
  EXPECT_NEAR(double(frames_before_1s), 1.0 / 0.014, 2.0);  // one frame every 14 ms
  EXPECT_EQ(frames_link_down, 0);
  EXPECT_NEAR(in.channel(5), 0.25, 0.003);
  EXPECT_TRUE(in.link_ok(3.0));
}

TEST(RemoteScript, BadScriptsNameFileLineAndColumn) {
  const std::string h = header();
  struct Case {
    std::string text, field;
  };
  const Case cases[] = {
      {"t_s,ch0,link\n0,0.5,1\n", "line 1"},
      {h + row(0, 1.5, 1), "line 2: ch0"},
      {h + row(0, 0.5, 2), "line 2: link"},
      {h + row(1, 0.5, 1) + row(1, 0.5, 1), "line 3: t_s"},
      {h + "0,0.5\n", "line 2"},
      {h + row(-1, 0.5, 1), "line 2: t_s"},
      {h + "nan" + row(0, 0.5, 1).substr(8), "line 2: t_s"},
  };
  for (const Case& c : cases) {
    try {
      parse_remote_script(c.text, "s.csv");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "s.csv");
      EXPECT_EQ(e.field(), c.field) << e.what();
    }
  }
  EXPECT_THROW(parse_remote_script("", "s.csv"), InputError);
  EXPECT_THROW(parse_remote_script(h, "s.csv"), InputError);
}
