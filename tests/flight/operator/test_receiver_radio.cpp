// Receivers as the operator logic sees them: SBUS and CRSF byte streams into
// the RemoteInput (link loss for each protocol: the time-out, SBUS's failsafe
// flag, CRSF's link quality 0), the remote file's protocol, the ExpressLRS
// file, a byte log replayed at the frames' rate, and the raw-byte recording
// of a serial receiver through a pseudo-terminal.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "flight/operator/radio_link_state.hpp"
#include "flight/operator/remote_radio.hpp"
#include "flight/operator/remote_replay.hpp"
#include "hardware/crsf_decoder.hpp"
#include "hardware/sbus_decoder.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
using Bytes = std::vector<std::uint8_t>;

std::array<std::uint16_t, 16> raw_all(std::uint16_t v) {
  std::array<std::uint16_t, 16> c{};
  c.fill(v);
  return c;
}
Bytes sbus(std::uint16_t v, bool failsafe = false, std::uint8_t footer = 0x00) {
  hw::SbusFrame f;
  f.channels = raw_all(v);
  f.failsafe = failsafe;
  f.footer = footer;
  const auto b = hw::encode_sbus_frame(f);
  return Bytes(b.begin(), b.end());
}
Bytes crsf(std::uint16_t v) {
  const auto b = hw::encode_crsf_channels(raw_all(v));
  return Bytes(b.begin(), b.end());
}
Bytes crsf_link(int lq) {
  hw::CrsfLinkStatistics s;
  s.uplink_rssi_1_dbm = -70;
  s.uplink_link_quality_pct = lq;
  const auto b = hw::encode_crsf_link_statistics(s);
  return Bytes(b.begin(), b.end());
}
RemoteConfig crsf_config() {
  RemoteConfig c;
  apply_radio_protocol(c, hw::RadioProtocol::Crsf);
  return c;
}
}  // namespace

TEST(RemoteConfigProtocol, CrsfDefaultsAndTheExpressLrsFile) {
  const RemoteConfig c = parse_remote_config("protocol: crsf\n", "x.yaml");
  EXPECT_EQ(c.protocol, hw::RadioProtocol::Crsf);
  EXPECT_EQ(c.serial.baud, 420000);
  EXPECT_EQ(c.serial.parity, 'N');
  EXPECT_EQ(c.serial.stop_bits, 1);
  EXPECT_EQ(c.raw_min, 172);
  EXPECT_EQ(c.raw_max, 1811);
  // The file's own values win over the protocol's defaults.
  const RemoteConfig d = parse_remote_config("protocol: crsf\nserial: {baud: 921600}\nframe_period_s: 0.002\n", "x.yaml");
  EXPECT_EQ(d.serial.baud, 921600);
  EXPECT_EQ(d.frame_period_s, 0.002);
  EXPECT_EQ(parse_remote_config("", "x.yaml").protocol, hw::RadioProtocol::Sbus);
  for (const char* bad : {"protocol: ppm\n", "protocol: [crsf]\n", "frame_period_s: 0\n", "frame_period_s: 2\n"}) {
    try {
      parse_remote_config(bad, "x.yaml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("x.yaml"), std::string::npos) << e.what();
    }
  }
  const RemoteConfig e = load_remote_config(test::repo_dir() + "/configs/remote/expresslrs.yaml");
  const RemoteConfig t = load_remote_config(test::repo_dir() + "/configs/remote/taranis.yaml");
  EXPECT_EQ(e.protocol, hw::RadioProtocol::Crsf);
  EXPECT_EQ(e.serial.baud, 420000);
  EXPECT_EQ(e.raw_min, 172);
  EXPECT_EQ(e.raw_max, 1811);
  // The same roles: every function but the arm switch on the Taranis channel; arm on AUX1 (channel 4).
  for (int f = 0; f < kRcFunctions; ++f)
    if (f != kRcArm) EXPECT_EQ(e.channel[std::size_t(f)], t.channel[std::size_t(f)]) << remote_function_name(f);
  EXPECT_EQ(e.channel[kRcArm], 4);
  EXPECT_EQ(t.channel[kRcArm], 9);
  EXPECT_EQ(e.link_timeout_s, t.link_timeout_s);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(e.stick[std::size_t(k)].at_min, t.stick[std::size_t(k)].at_min);
}

TEST(ReceiverStream, SbusLinkLossByTimeOutAndFailsafeFlag) {
  RemoteConfig c;  // SBUS, 175..1825, 0.1 s
  RemoteInput in(c);
  ReceiverStream s(c);
  const Bytes mid = sbus(1000);
  double t = 0;
  for (; t < 0.5; t += 0.014) s.push(t, in, mid.data(), mid.size());
  EXPECT_TRUE(in.link_ok(t));
  EXPECT_NEAR(in.channel(3), 825.0 / 1650.0, 1e-12);
  EXPECT_EQ(radio_link_state(in, t), TelemetryRadioLink::Ok);
  EXPECT_EQ(in.link_quality_pct(), -1);  // SBUS reports none
  const double last = t - 0.014;
  EXPECT_TRUE(in.link_ok(last + 0.1));
  EXPECT_FALSE(in.link_ok(last + 0.101));
  EXPECT_EQ(radio_link_state(in, last + 0.2), TelemetryRadioLink::TimedOut);
  // Frames again, then one with the failsafe flag (an SBUS2 frame, slot bursts after it): lost at once.
  for (int k = 0; k < 5; ++k, t += 0.014) s.push(t, in, mid.data(), mid.size());
  EXPECT_TRUE(in.link_ok(t));
  Bytes fs = sbus(1000, true, 0x14);
  fs.insert(fs.end(), {0x13, 0x0F, 0x00});
  s.push(t, in, fs.data(), fs.size());
  EXPECT_FALSE(in.link_ok(t));
  EXPECT_EQ(radio_link_state(in, t), TelemetryRadioLink::Failsafe);
  EXPECT_EQ(s.decoder().sbus().telemetry_slots(), 1);
}

TEST(ReceiverStream, CrsfLinkLossByTimeOutAndLinkQualityZero) {
  const RemoteConfig c = crsf_config();
  RemoteInput in(c);
  ReceiverStream s(c);
  double t = 0;
  const Bytes ch = crsf(992);
  for (; t < 0.3; t += 0.004) s.push(t, in, ch.data(), ch.size());
  EXPECT_TRUE(in.link_ok(t));
  EXPECT_NEAR(in.channel(0), (992.0 - 172) / 1639, 1e-12);
  // Channel frames stop: lost after the time-out.
  EXPECT_FALSE(in.link_ok(t - 0.004 + 0.11));
  EXPECT_EQ(radio_link_state(in, t + 0.2), TelemetryRadioLink::TimedOut);
  // Channel frames keep coming but the receiver reports link quality 0 (a "hold" failsafe): lost at once.
  for (int k = 0; k < 5; ++k, t += 0.004) s.push(t, in, ch.data(), ch.size());
  const Bytes good = crsf_link(96), zero = crsf_link(0);
  s.push(t, in, good.data(), good.size());
  EXPECT_TRUE(in.link_ok(t));
  EXPECT_EQ(in.link_quality_pct(), 96);
  s.push(t, in, zero.data(), zero.size());
  s.push(t, in, ch.data(), ch.size());
  EXPECT_FALSE(in.link_ok(t));
  EXPECT_EQ(radio_link_state(in, t), TelemetryRadioLink::NoLinkQuality);
  EXPECT_STREQ(to_string(radio_link_state(in, t)), "no_link_quality");
  // The link quality recovers: the link is back.
  s.push(t, in, good.data(), good.size());
  s.push(t, in, ch.data(), ch.size());
  EXPECT_TRUE(in.link_ok(t));
}

TEST(ReplayRadio, PacedByTheFramesRate) {
  RemoteConfig c = crsf_config();
  c.frame_period_s = 0.01;
  Bytes log = {0x11, 0x22};  // garbage first
  for (int k = 0; k < 50; ++k) {
    const Bytes f = crsf(std::uint16_t(172 + 30 * k));
    log.insert(log.end(), f.begin(), f.end());
    if (k == 20) {
      const Bytes l = crsf_link(0);
      log.insert(log.end(), l.begin(), l.end());
    }
  }
  ReplayRadio r(log, c, "log.bin");
  EXPECT_EQ(r.frames(), 50);
  EXPECT_DOUBLE_EQ(r.end_s(), 0.49);
  RemoteInput in(c);
  r.poll(0.0, in);
  EXPECT_EQ(in.frames(), 1);  // frame 0 at t = 0
  r.poll(0.095, in);
  EXPECT_EQ(in.frames(), 10);  // frames 0..9 by t = 0.095
  EXPECT_NEAR(in.last_valid_s(), 0.09, 1e-12);
  EXPECT_TRUE(in.link_ok(0.095));
  r.poll(0.205, in);
  EXPECT_EQ(in.frames(), 21);
  EXPECT_TRUE(in.link_ok(0.205));  // the link statistics came after frame 20
  r.poll(0.215, in);
  EXPECT_FALSE(in.link_ok(0.215));  // link quality 0 from then on
  r.poll(10.0, in);
  EXPECT_EQ(in.frames(), 50);
  EXPECT_EQ(r.decoder().discarded_bytes(), 2);
  EXPECT_FALSE(in.link_ok(10.0));
  // A byte log without a frame of the file's protocol.
  EXPECT_THROW(ReplayRadio(sbus(1000), c, "sbus.bin"), InputError);
}

TEST(SerialRadio, RecordsTheRawBytesOfACrsfReceiver) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string dev = ::ptsname(master);
  const RemoteConfig c = crsf_config();
  const std::string path = test::temp_dir("serial_radio_record") + "/rx.bin";
  SerialRadio radio(dev, c);
  EXPECT_STREQ(radio.name(), "crsf");
  EXPECT_EQ(radio.port().status().baud_out, 420000u);
  radio.record_to(path);
  Bytes sent = {0x00, 0x7F};
  for (int k = 0; k < 20; ++k) {
    const Bytes f = crsf(std::uint16_t(500 + k));
    sent.insert(sent.end(), f.begin(), f.end());
  }
  const Bytes l = crsf_link(77);
  sent.insert(sent.end(), l.begin(), l.end());
  ASSERT_EQ(::write(master, sent.data(), sent.size()), ssize_t(sent.size()));
  RemoteInput in(c);
  const auto t0 = std::chrono::steady_clock::now();
  while (in.link_quality_pct() != 77 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3)) {
    radio.port_wait(0.05);
    radio.poll(0.0, in);
  }
  EXPECT_EQ(in.frames(), 20);
  EXPECT_EQ(in.link_quality_pct(), 77);
  EXPECT_FALSE(std::ifstream(path).good());  // not before the recording is finished
  EXPECT_EQ(radio.finish_recording(), long(sent.size()));
  std::ifstream f(path, std::ios::binary);
  const Bytes got((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got, sent);
  ::close(master);
}
