// momav fly with a scripted transmitter, and momav remote on a pseudo-terminal,
// as a user runs them.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <vector>

#include "test_support.hpp"

using momav::test::run_momav;

namespace {
std::string script_row(double t, double z, double arm, int link) {
  std::string r = std::to_string(t);
  for (int k = 0; k < 16; ++k) r += "," + std::to_string(k == 0 ? z : k == 9 ? arm : 0.5);
  return r + "," + std::to_string(link) + "\n";
}
std::string script_header() {
  std::string h = "t_s";
  for (int k = 0; k < 16; ++k) h += ",ch" + std::to_string(k);
  return h + ",link\n";
}
}  // namespace

TEST(CmdFlyRemote, ScriptedFlightPrintsTheOperatorJsonFields) {
  const std::string dir = momav::test::temp_dir("cmdfly_remote");
  {
    std::ofstream s(dir + "/hop.csv");
    s << script_header() << script_row(0, 0, 0, 1) << script_row(1, 0, 1, 1) << script_row(2, 0.8, 1, 1)
      << script_row(7, 0.0, 1, 1) << script_row(11, 0.0, 0, 1) << script_row(12, 0.0, 0, 1);
  }
  const auto r = run_momav("fly --sim --fast --remote-script " + dir + "/hop.csv --json --no-log");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["arming_rejections"].is_array());
  EXPECT_TRUE(j["arming_rejections"].empty());
  EXPECT_NEAR(j["armed_at_s"].get<double>(), 1.05, 0.1);
  EXPECT_GT(j["takeoff_at_s"].get<double>(), 2.0);
  // z stick 0.8: set-point -0.15 + 0.95 * 0.8 = 0.61 m.
  EXPECT_NEAR(j["max_height_m"].get<double>(), 0.61, 0.03);
  EXPECT_TRUE(j["landed"].get<bool>());
  EXPECT_LT(j["touchdown_speed_m_s"].get<double>(), 0.5);
  EXPECT_EQ(j["link_losses"], 0);
  EXPECT_TRUE(j["failsafe"].is_null());
  EXPECT_EQ(j["outcome"], "landed");

  // Switch up with the z stick up: rejected with its reason; link loss later: land (exit 3, a failsafe ran).
  {
    std::ofstream s(dir + "/lost.csv");
    s << script_header() << script_row(0, 0, 0, 1) << script_row(0.5, 0.5, 1, 1) << script_row(1, 0, 0, 1)
      << script_row(1.5, 0, 1, 1) << script_row(2.5, 1.0, 1, 1) << script_row(6, 1.0, 1, 0) << script_row(15, 1, 1, 0);
  }
  const auto l = run_momav("fly --sim --fast --remote-script " + dir + "/lost.csv --json --no-log");
  EXPECT_EQ(l.status, 3) << l.err;
  const auto k = nlohmann::json::parse(l.out);
  ASSERT_EQ(k["arming_rejections"].size(), 1u);
  EXPECT_EQ(k["arming_rejections"][0]["reason"], "sticks_not_nominal");
  EXPECT_TRUE(k["arming_rejections"][0]["t_s"].is_number());
  EXPECT_EQ(k["link_losses"], 1);
  EXPECT_EQ(k["failsafe"], "link_loss_land");
  EXPECT_TRUE(k["landed"].get<bool>());
  EXPECT_LT(k["touchdown_speed_m_s"].get<double>(), 0.5);
  EXPECT_NE(l.err.find("arming rejected: sticks_not_nominal"), std::string::npos) << l.err;

  EXPECT_EQ(k["outcome"], "failsafe_landed");

  // `cut` stops the motors at about 0.8 m: a crash, reported as one (exit 4), whatever the failsafe's name.
  const auto c = run_momav("fly --sim --fast --remote-script " + dir + "/lost.csv --link-loss cut --json --no-log");
  EXPECT_EQ(c.status, 4) << c.err;
  const auto m = nlohmann::json::parse(c.out);
  EXPECT_EQ(m["failsafe"], "link_loss_cut");
  EXPECT_EQ(m["faults"][0]["fault"], "radio_link_lost");
  EXPECT_EQ(m["outcome"], "crashed");
  ASSERT_TRUE(m["motors_stopped_at_height_m"].is_number()) << m.dump();
  EXPECT_GT(m["motors_stopped_at_height_m"].get<double>(), 0.5);
  const auto text = run_momav("fly --sim --fast --remote-script " + dir + "/lost.csv --link-loss cut --no-log");
  EXPECT_EQ(text.status, 4);
  EXPECT_EQ(text.out.rfind("outcome: crashed", 0), 0u) << text.out;  // the summary leads with it
}

TEST(CmdFlyRemote, BadScriptsAndRemoteFilesAreExitTwo) {
  const std::string dir = momav::test::temp_dir("cmdfly_remote_bad");
  {
    std::ofstream(dir + "/bad.csv") << script_header() << "0,0.5\n";
    std::ofstream(dir + "/bad.yaml") << "channels: {arm: 16}\n";
    std::ofstream(dir + "/ok.csv") << script_header() << script_row(0, 0, 0, 1) << script_row(1, 0, 0, 1);
  }
  auto r = run_momav("fly --sim --fast --remote-script " + dir + "/bad.csv --no-log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv"), std::string::npos) << r.err;
  r = run_momav("fly --sim --fast --remote-script " + dir + "/ok.csv --remote-config " + dir + "/bad.yaml --no-log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("channels.arm"), std::string::npos) << r.err;
  r = run_momav("fly --sim --fast --remote-script " + dir + "/missing.csv --no-log");
  EXPECT_EQ(r.status, 2);
  r = run_momav("fly --sim --fast --remote-script " + dir + "/ok.csv --link-loss hover --no-log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--link-loss"), std::string::npos);
  r = run_momav("fly --bus /dev/null --remote-script " + dir + "/ok.csv --no-log");
  EXPECT_EQ(r.status, 2);
  r = run_momav("fly --sim --fast --remote /dev/null --no-log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a serial port"), std::string::npos) << r.err;
  r = run_momav("remote --device /dev/null --duration 0.1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/dev/null"), std::string::npos);
}

TEST(CmdRemote, PrintsTheLiveChannelsFromAPseudoTerminal) {
  int master = -1, slave = -1;
  char name[256];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  // An SBUS frame packed here (0x0F, 16 x 11 bits LSB first, flags 0, 0x00): channel c = 175 + 100 c,
  // normalised (100 c) / 1650.
  std::array<std::uint8_t, 25> bytes{};
  bytes[0] = 0x0F;
  for (int c = 0; c < 16; ++c)
    for (int b = 0; b < 11; ++b)
      if (((175 + 100 * c) >> b) & 1) bytes[std::size_t(1 + (11 * c + b) / 8)] |= std::uint8_t(1 << ((11 * c + b) % 8));
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    while (!stop) {
      (void)!::write(master, bytes.data(), bytes.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(14));
    }
  });
  const auto r = run_momav(std::string("remote --device ") + name + " --direct --duration 1.0 --json");
  stop = true;
  writer.join();
  ::close(master);
  ::close(slave);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["baud"], 100000);
  EXPECT_GT(j["frames"].get<int>(), 30);
  EXPECT_TRUE(j["link_ok"].get<bool>());
  for (int c = 0; c < 16; ++c) {
    EXPECT_EQ(j["raw"][c], 175 + 100 * c);
    EXPECT_NEAR(j["normalised"][c].get<double>(), std::min(1.0, 100.0 * c / 1650.0), 1e-12);
  }
  EXPECT_EQ(j["functions"]["arm"]["channel"], 9);
  EXPECT_NEAR(j["functions"]["arm"]["value"].get<double>(), 900.0 / 1650.0, 1e-9);
}

// ---- momav remote --replay and --protocol crsf ----------------------------
namespace {
using Bytes = std::vector<std::uint8_t>;
// 16 x 11 bits, least significant bit first, one bit at a time.
Bytes pack_bits(const std::array<int, 16>& ch) {
  Bytes p(22, 0);
  for (int c = 0; c < 16; ++c)
    for (int b = 0; b < 11; ++b)
      if ((ch[std::size_t(c)] >> b) & 1) p[std::size_t((11 * c + b) / 8)] |= std::uint8_t(1 << ((11 * c + b) % 8));
  return p;
}
Bytes sbus_bytes(const std::array<int, 16>& ch, std::uint8_t flags, std::uint8_t footer) {
  Bytes f{0x0F};
  const Bytes p = pack_bits(ch);
  f.insert(f.end(), p.begin(), p.end());
  f.push_back(flags);
  f.push_back(footer);
  return f;
}
std::uint8_t crc8_d5(const Bytes& b, std::size_t from) {
  unsigned c = 0;
  for (std::size_t i = from; i < b.size(); ++i) {
    c ^= b[i];
    for (int k = 0; k < 8; ++k) c = (c & 0x80) ? ((c << 1) ^ 0xD5) & 0xFF : (c << 1) & 0xFF;
  }
  return std::uint8_t(c);
}
Bytes crsf_bytes(std::uint8_t type, const Bytes& payload) {
  Bytes f{0xC8, std::uint8_t(payload.size() + 2), type};
  f.insert(f.end(), payload.begin(), payload.end());
  f.push_back(crc8_d5(f, 2));
  return f;
}
std::array<int, 16> chans(int base) {
  std::array<int, 16> c{};
  for (int k = 0; k < 16; ++k) c[std::size_t(k)] = base + 10 * k;
  return c;
}
void put(Bytes& s, const Bytes& f) { s.insert(s.end(), f.begin(), f.end()); }
void write_file(const std::string& path, const Bytes& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}
int count_lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }
}  // namespace

TEST(CmdRemote, ReplaysAnSbus2ByteLog) {
  const std::string dir = momav::test::temp_dir("cmd_remote_replay_sbus");
  Bytes s{0x01, 0x0F, 0x02};  // garbage
  const std::uint8_t footers[5] = {0x00, 0x04, 0x14, 0x24, 0x34};
  for (int k = 0; k < 5; ++k) {
    put(s, sbus_bytes(chans(200 + k), k == 2 ? 0x04 : k == 4 ? 0x08 : 0x00, footers[k]));
    if (k > 0) s.insert(s.end(), {std::uint8_t(k == 1 ? 0x03 : k == 2 ? 0x13 : k == 3 ? 0x0B : 0x1B), 0x0F, 0x00});
  }
  write_file(dir + "/sbus.bin", s);
  const auto r = run_momav("remote --replay " + dir + "/sbus.bin --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["frames"].size(), 5u);
  for (int k = 0; k < 5; ++k) {
    const auto& f = j["frames"][std::size_t(k)];
    for (int c = 0; c < 16; ++c) EXPECT_EQ(f["channels"][std::size_t(c)], 200 + k + 10 * c);
    EXPECT_EQ(f["footer"], footers[k]);
    EXPECT_EQ(f["frame_lost"], k == 2);
    EXPECT_EQ(f["failsafe"], k == 4);
  }
  EXPECT_EQ(j["discarded_bytes"], 3);
  EXPECT_EQ(j["crc_errors"], 0);
  EXPECT_EQ(j["telemetry_slots"], 4);
  EXPECT_EQ(j["footers"]["0x24"], 1);
  // The human table: one line per frame and the counters.
  const auto h = run_momav("remote --replay " + dir + "/sbus.bin");
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_NE(h.out.find("0x14 sbus2_slots_8_15  LOST"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("FAILSAFE"), std::string::npos);
  EXPECT_NE(h.out.find("3 discarded bytes"), std::string::npos) << h.out;
}

TEST(CmdRemote, ReplaysACrsfByteLogWithLinkStatistics) {
  const std::string dir = momav::test::temp_dir("cmd_remote_replay_crsf");
  Bytes s;
  const Bytes rc1 = crsf_bytes(0x16, pack_bits(chans(172)));
  s.insert(s.end(), rc1.begin() + 12, rc1.end());  // begins mid-frame
  put(s, rc1);
  put(s, crsf_bytes(0x14, {60, 65, 100, 0xF6, 1, 5, 3, 75, 99, 8}));  // LQ 100, SNR -10
  put(s, crsf_bytes(0x08, {0x00, 0xA8, 0x00, 0x12, 0x00, 0x04, 0xB0, 0x55}));  // battery
  Bytes bad = crsf_bytes(0x16, pack_bits(chans(500)));
  bad[9] ^= 0x40;
  put(s, bad);  // a CRC error
  put(s, crsf_bytes(0x16, pack_bits(chans(992))));
  put(s, crsf_bytes(0x28, {0x00, 0xEA}));  // device ping (extended header)
  put(s, crsf_bytes(0x14, {110, 112, 0, 0xF0, 0, 5, 3, 0, 0, 0}));  // link quality 0: link lost
  put(s, crsf_bytes(0x16, pack_bits(chans(1500))));
  write_file(dir + "/crsf.bin", s);
  const auto r = run_momav("remote --replay " + dir + "/crsf.bin --protocol crsf --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["frames"].size(), 3u);
  EXPECT_TRUE(j["frames"][0]["link"].is_null());
  EXPECT_EQ(j["frames"][0]["channels"][15], 172 + 150);
  EXPECT_EQ(j["frames"][1]["channels"][0], 992);
  EXPECT_EQ(j["frames"][1]["link"]["uplink_link_quality_pct"], 100);
  EXPECT_EQ(j["frames"][1]["link"]["uplink_snr_db"], -10);
  EXPECT_EQ(j["frames"][1]["link"]["uplink_rssi_1_dbm"], -60);
  EXPECT_EQ(j["frames"][1]["link"]["downlink_link_quality_pct"], 99);
  EXPECT_EQ(j["frames"][1]["link"]["uplink_tx_power_mw"], 100);
  EXPECT_EQ(j["frames"][2]["link"]["uplink_link_quality_pct"], 0);
  EXPECT_EQ(j["crc_errors"], 1);
  EXPECT_EQ(j["discarded_bytes"], 26 - 12 + 26);
  EXPECT_EQ(j["frame_types"]["0x08"], 1);
  EXPECT_EQ(j["frame_types"]["0x28"], 1);
  EXPECT_EQ(j["other_frames"], 2);
}

TEST(CmdRemote, BadReplayFilesAreOneLineExitTwo) {
  const std::string dir = momav::test::temp_dir("cmd_remote_replay_bad");
  write_file(dir + "/empty.bin", {});
  write_file(dir + "/text.bin", Bytes{'h', 'e', 'l', 'l', 'o', '\n'});
  for (const std::string& args :
       {"remote --replay " + dir + "/missing.bin", "remote --replay " + dir + "/empty.bin --json",
        "remote --replay " + dir + "/text.bin", "remote --replay " + dir + "/text.bin --protocol crsf --json",
        "remote --replay " + dir, "remote --replay " + dir + "/text.bin --protocol ppm"}) {
    const auto r = run_momav(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(CmdRemote, ShowsCrsfChannelsAndLinkStatisticsFromAPseudoTerminal) {
  int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string name = ::ptsname(master);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  Bytes burst = crsf_bytes(0x16, pack_bits(chans(172)));
  put(burst, crsf_bytes(0x14, {55, 58, 87, 0x09, 1, 6, 2, 70, 95, 0xFB}));  // LQ 87, SNR 9, down SNR -5
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    while (!stop) {
      (void)!::write(master, burst.data(), burst.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  const auto r = run_momav("remote --device " + name + " --protocol crsf --duration 1.0 --json");
  stop = true;
  writer.join();
  ::close(master);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["protocol"], "crsf");
  EXPECT_EQ(j["baud"], 420000);
  EXPECT_GT(j["frames"].get<int>(), 30);
  EXPECT_GT(j["frames_per_second"].get<double>(), 30.0);
  EXPECT_LT(j["frames_per_second"].get<double>(), 110.0);
  EXPECT_TRUE(j["link_ok"].get<bool>());
  EXPECT_EQ(j["link"]["uplink_link_quality_pct"], 87);
  EXPECT_EQ(j["link"]["downlink_snr_db"], -5);
  EXPECT_EQ(j["raw"][0], 172);
  // CRSF's 172..1811 maps to [0, 1]: channel 9 (arm) at 262 -> 90 / 1639.
  EXPECT_NEAR(j["normalised"][9].get<double>(), 90.0 / 1639.0, 1e-12);
}

// ---- momav fly --sim --remote-replay: a receiver's byte log as the transmitter ----
namespace {
// A CRSF byte log for configs/remote/expresslrs.yaml (a frame every 10 ms): the hop of
// ScriptedFlightPrintsTheOperatorJsonFields, with the arm switch on channel 4.
Bytes crsf_hop(double lq_zero_at_s) {
  Bytes s;
  const int centre = 992, low = 172, high = 1811, z08 = 172 + int(0.8 * 1639);
  for (int k = 0; k <= 1200; ++k) {
    const double t = 0.01 * k;
    std::array<int, 16> ch{};
    ch.fill(centre);
    ch[10] = ch[11] = low;  // trajectory switches down
    ch[0] = (t >= 2 && t < 7) ? z08 : low;
    ch[4] = (t >= 1 && t < 11) ? high : low;
    put(s, crsf_bytes(0x16, pack_bits(ch)));
    if (k % 25 == 0) {
      const std::uint8_t lq = (lq_zero_at_s > 0 && t >= lq_zero_at_s) ? 0 : 100;
      put(s, crsf_bytes(0x14, {50, 52, lq, 10, 0, 7, 3, 60, lq, 8}));
    }
    if (k % 100 == 0) put(s, crsf_bytes(0x08, {0x00, 0xA8, 0x00, 0x12, 0x00, 0x04, 0xB0, 0x55}));  // battery
  }
  return s;
}
}  // namespace

TEST(CmdFlyRemote, ReplaysACrsfByteLogAsTheTransmitter) {
  const std::string dir = momav::test::temp_dir("cmdfly_remote_replay");
  write_file(dir + "/hop.bin", crsf_hop(-1));
  const std::string base = "fly --sim --fast --remote-config configs/remote/expresslrs.yaml --json --no-log --remote-replay ";
  const auto r = run_momav(base + dir + "/hop.bin");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["arming_rejections"].empty());
  EXPECT_NEAR(j["armed_at_s"].get<double>(), 1.05, 0.1);
  // z stick 0.8: set-point -0.15 + 0.95 * 0.8 = 0.61 m.
  EXPECT_NEAR(j["max_height_m"].get<double>(), 0.61, 0.03);
  EXPECT_TRUE(j["landed"].get<bool>());
  EXPECT_EQ(j["link_losses"], 0);
  EXPECT_TRUE(j["failsafe"].is_null());
  EXPECT_NEAR(j["duration_s"].get<double>(), 12.0, 0.05);  // until the last frame

  // Link quality 0 from 5 s (channel frames keep coming): the link is lost, land (exit 3).
  write_file(dir + "/lq0.bin", crsf_hop(5.0));
  const auto l = run_momav(base + dir + "/lq0.bin");
  EXPECT_EQ(l.status, 3) << l.err;
  const auto k = nlohmann::json::parse(l.out);
  EXPECT_EQ(k["link_losses"], 1);
  EXPECT_EQ(k["failsafe"], "link_loss_land");
  EXPECT_TRUE(k["landed"].get<bool>());
  EXPECT_NE(l.err.find("receiver reports link quality 0"), std::string::npos) << l.err;

  // The log records the link state and quality per tick.
  const auto g = run_momav("fly --sim --fast --remote-config configs/remote/expresslrs.yaml --log " + dir +
                           "/f.csv --remote-replay " + dir + "/lq0.bin");
  EXPECT_EQ(g.status, 3) << g.err;
  std::ifstream csv(dir + "/f.csv");
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_EQ(header.substr(header.size() - std::string("radio_link,radio_link_quality_pct,tick_overruns").size()),
            "radio_link,radio_link_quality_pct,tick_overruns");
  bool saw_ok100 = false, saw_zero = false;
  while (std::getline(csv, line)) {
    saw_ok100 |= line.find(",ok,100,") != std::string::npos;
    saw_zero |= line.find(",no_link_quality,0") != std::string::npos;
  }
  EXPECT_TRUE(saw_ok100);
  EXPECT_TRUE(saw_zero);
}

TEST(CmdFlyRemote, BadReplayAndRecordingOptionsAreExitTwo) {
  const std::string dir = momav::test::temp_dir("cmdfly_remote_replay_bad");
  write_file(dir + "/sbus.bin", sbus_bytes(chans(300), 0, 0));
  auto r = run_momav("fly --sim --fast --no-log --remote-replay " + dir + "/missing.bin");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  // An SBUS log with the CRSF remote file: no frame of its protocol.
  r = run_momav("fly --sim --fast --no-log --remote-config configs/remote/expresslrs.yaml --remote-replay " + dir + "/sbus.bin");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("sbus.bin"), std::string::npos) << r.err;
  r = run_momav("fly --sim --fast --no-log --remote-replay " + dir + "/sbus.bin --remote-protocol ppm");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--remote-protocol"), std::string::npos) << r.err;
  r = run_momav("fly --bus /dev/null --no-log --remote-replay " + dir + "/sbus.bin");
  EXPECT_EQ(r.status, 2);
  r = run_momav("fly --sim --fast --no-log --remote-log " + dir + "/rx.bin");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--remote-log"), std::string::npos) << r.err;
}
