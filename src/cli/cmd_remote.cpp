// momav remote: the transmitter's live channels over the receiver's serial
// link (SBUS or CRSF), for setting up a transmitter before flying; and
// `--replay FILE`: a raw byte log of such a link decoded frame by frame
// (docs/flight.md).
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "flight/operator/remote_config.hpp"
#include "flight/operator/remote_input.hpp"
#include "flight/operator/remote_radio.hpp"
#include "hardware/radio_byte_log.hpp"
#include "hardware/radio_stream.hpp"
#include "hardware/serial_port.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::cli {
using namespace momav::flight;
namespace {

struct Args {
  std::string device, remote_config = "configs/remote/taranis.yaml", protocol, replay;
  bool direct = false, json = false;
  int baud = 0;
  double duration = 0, interval = 0.25;
};

// --protocol, else the remote file's.
hw::RadioProtocol protocol_of(const Args& a, const RemoteConfig& c) {
  hw::RadioProtocol p = c.protocol;
  if (!a.protocol.empty() && !hw::parse_radio_protocol(a.protocol, p))
    throw InputError("", "--protocol", "expected sbus or crsf, got '" + a.protocol + "'");
  return p;
}

RemoteConfig load_config(const Args& a) {
  return load_remote_config(io::resolve_data_file(a.remote_config, "configs/remote", ".yaml"));
}

nlohmann::json link_json(const hw::CrsfLinkStatistics& l) {
  return {{"uplink_rssi_1_dbm", l.uplink_rssi_1_dbm},
          {"uplink_rssi_2_dbm", l.uplink_rssi_2_dbm},
          {"uplink_link_quality_pct", l.uplink_link_quality_pct},
          {"uplink_snr_db", l.uplink_snr_db},
          {"active_antenna", l.active_antenna},
          {"rf_mode", l.rf_mode},
          {"uplink_tx_power_index", l.uplink_tx_power_index},
          {"uplink_tx_power_mw", l.uplink_tx_power_mw()},
          {"downlink_rssi_dbm", l.downlink_rssi_dbm},
          {"downlink_link_quality_pct", l.downlink_link_quality_pct},
          {"downlink_snr_db", l.downlink_snr_db}};
}

std::string link_text(const hw::CrsfLinkStatistics& l) {
  return fmt::format("LQ {}% RSSI {}/{} dBm SNR {} dB mode {} {} mW | down LQ {}% RSSI {} dBm SNR {} dB",
                     l.uplink_link_quality_pct, l.uplink_rssi_1_dbm, l.uplink_rssi_2_dbm, l.uplink_snr_db, l.rf_mode,
                     l.uplink_tx_power_mw(), l.downlink_link_quality_pct, l.downlink_rssi_dbm, l.downlink_snr_db);
}

std::string footer_text(std::uint8_t footer) { return fmt::format("0x{:02X} {}", footer, hw::sbus_footer_name(footer)); }

nlohmann::json footer_counts(const std::array<long, hw::kSbusFooterKinds>& n) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < hw::kSbusFooterKinds; ++k) j[fmt::format("0x{:02X}", hw::kSbusFooters[std::size_t(k)])] = n[std::size_t(k)];
  return j;
}

// The remote file for protocol p (its serial line and range when it is of
// that protocol, else p's defaults), then --direct and --baud.
RemoteConfig config_for(const Args& a, RemoteConfig c, hw::RadioProtocol p) {
  apply_radio_protocol(c, p);
  if (a.direct) {
    if (p != hw::RadioProtocol::Sbus) throw InputError("", "--direct", "only for --protocol sbus");
    c.serial = hw::SerialSettings::sbus_direct();
  }
  if (a.baud != 0) {
    if (a.baud < 50 || a.baud > 4000000) throw InputError("", "--baud", fmt::format("{} is out of range 50..4000000", a.baud));
    c.serial.baud = a.baud;
  }
  return c;
}

void replay(const Args& a) {
  const hw::RadioProtocol p = protocol_of(a, load_config(a));
  const std::vector<std::uint8_t> bytes = hw::read_radio_byte_log(a.replay);
  const hw::RadioByteLogSummary s = hw::decode_radio_byte_log(bytes.data(), bytes.size(), p);
  hw::require_radio_frames(s, a.replay);
  const bool crsf = p == hw::RadioProtocol::Crsf;
  if (a.json) {
    nlohmann::json frames = nlohmann::json::array();
    for (const hw::RadioChannelFrame& f : s.frames) {
      nlohmann::json ch = nlohmann::json::array();
      for (std::uint16_t v : f.raw) ch.push_back(v);
      if (crsf)
        frames.push_back({{"channels", ch}, {"link", f.has_link ? link_json(f.link) : nlohmann::json(nullptr)}});
      else
        frames.push_back({{"channels", ch}, {"frame_lost", f.frame_lost}, {"failsafe", f.failsafe}, {"footer", f.footer}});
    }
    nlohmann::json j{{"file", a.replay},
                     {"protocol", hw::to_string(p)},
                     {"bytes", s.bytes},
                     {"frames", frames},
                     {"discarded_bytes", s.discarded_bytes},
                     {"crc_errors", s.crc_errors}};
    if (crsf) {
      nlohmann::json types = nlohmann::json::object();
      for (int t = 0; t < 256; ++t)
        if (s.type_counts[std::size_t(t)] > 0) types[fmt::format("0x{:02X}", t)] = s.type_counts[std::size_t(t)];
      j["link_frames"] = s.link_frames;
      j["other_frames"] = s.other_frames;
      j["frame_types"] = types;
      j["min_link_quality_pct"] = s.min_link_quality_pct < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.min_link_quality_pct);
    } else {
      j["footers"] = footer_counts(s.footers);
      j["telemetry_bytes"] = s.telemetry_bytes;
      j["telemetry_slots"] = s.telemetry_slots;
      j["lost_frames"] = s.lost_frames;
      j["failsafe_frames"] = s.failsafe_frames;
    }
    print_json(j);
    return;
  }
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    const hw::RadioChannelFrame& f = s.frames[k];
    std::string line = fmt::format("{:6d} ", k);
    for (std::uint16_t v : f.raw) line += fmt::format(" {:4d}", v);
    if (crsf) {
      line += f.has_link ? "  " + link_text(f.link) : "  (no link statistics yet)";
    } else {
      line += "  " + footer_text(f.footer);
      if (f.frame_lost) line += "  LOST";
      if (f.failsafe) line += "  FAILSAFE";
    }
    std::cout << line << "\n";
  }
  std::cout << fmt::format("{}: {} bytes, {} {} channel frames, {} discarded bytes, {} CRC errors\n", a.replay, s.bytes,
                           s.frames.size(), hw::to_string(p), s.discarded_bytes, s.crc_errors);
  if (crsf) {
    std::cout << fmt::format("link statistics frames {}, other frames {} (types:", s.link_frames, s.other_frames);
    for (int t = 0; t < 256; ++t)
      if (s.type_counts[std::size_t(t)] > 0 && t != hw::kCrsfTypeRcChannels && t != hw::kCrsfTypeLinkStatistics)
        std::cout << fmt::format(" 0x{:02X} x{}", t, s.type_counts[std::size_t(t)]);
    std::cout << ")\n";
  } else {
    std::cout << fmt::format("frame lost {}, failsafe {}, telemetry slots {} ({} bytes); footers:", s.lost_frames,
                             s.failsafe_frames, s.telemetry_slots, s.telemetry_bytes);
    for (int k = 0; k < hw::kSbusFooterKinds; ++k)
      if (s.footers[std::size_t(k)] > 0) std::cout << " " << footer_text(hw::kSbusFooters[std::size_t(k)]) << " x" << s.footers[std::size_t(k)];
    std::cout << "\n";
  }
  std::cout.flush();
}

void live(const Args& a) {
  if (a.duration < 0 || !std::isfinite(a.duration)) throw InputError("", "--duration", "must be >= 0");
  require_positive(a.interval, "--interval");
  const RemoteConfig file = load_config(a);
  const hw::RadioProtocol p = protocol_of(a, file);
  const bool crsf = p == hw::RadioProtocol::Crsf;
  const RemoteConfig c = config_for(a, file, p);
  const std::string dev = a.device.empty() ? c.device : a.device;
  SerialRadio radio(dev, c);
  const hw::RadioStreamDecoder& dec = radio.decoder();
  RemoteInput in(c);
  const hw::SerialStatus st = radio.port().status();
  std::fprintf(stderr, "momav remote: %s, %s at %u baud, 8%c%d; Ctrl-C stops\n", dev.c_str(), crsf ? "CRSF" : "SBUS",
               st.baud_out, st.parity, st.stop_bits);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto now_s = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  auto link_up = [&](double t) { return in.link_ok(t); };  // time-out, failsafe flag, link quality 0
  double next_print = 0, rate_t = 0, fps = 0;
  long rate_frames = 0;
  while (!io::interrupted() && (a.duration <= 0 || now_s() < a.duration)) {
    radio.port_wait(0.02);
    radio.poll(now_s(), in);
    const double t = now_s();
    if (t - rate_t >= 1.0) {  // frames per second over the last second
      fps = double(dec.channel_frames() - rate_frames) / (t - rate_t);
      rate_frames = dec.channel_frames();
      rate_t = t;
    }
    if (!a.json && t >= next_print) {
      next_print = t + a.interval;
      const hw::RadioChannelFrame& f = dec.last();
      std::string line = fmt::format("{:7.2f} s  link {}  {:5.1f} frames/s  frames {} (lost {}, bad bytes {}", t,
                                     link_up(t) ? "up  " : in.receiver_failsafe() ? "FAILSAFE" : in.link_quality_zero() ? "LQ 0" : "LOST", fps,
                                     dec.channel_frames(), in.lost_frames(), dec.discarded_bytes());
      if (crsf) {
        line += fmt::format(", CRC errors {})  ", dec.crc_errors());
        line += dec.crsf().has_link() ? link_text(dec.crsf().last_link()) : "no link statistics";
      } else {
        line += fmt::format(")  {}{}{}", dec.has_channels() ? footer_text(f.footer) : "-", f.frame_lost ? " LOST" : "",
                            f.failsafe ? " FAILSAFE" : "");
      }
      for (int k = 0; k < kRcFunctions; ++k) line += fmt::format("  {} {:.3f}", remote_function_name(k), in.function(k));
      line += "  |";
      for (int k = 0; k < 16; ++k) line += fmt::format(" {}", f.raw[std::size_t(k)]);
      std::cout << line << std::endl;
    }
  }
  const double t = now_s();
  const hw::RadioChannelFrame& f = dec.last();
  if (a.json) {
    nlohmann::json raw = nlohmann::json::array(), norm = nlohmann::json::array(), smooth = nlohmann::json::array();
    for (int k = 0; k < 16; ++k) {
      raw.push_back(f.raw[std::size_t(k)]);
      norm.push_back(hw::normalise_sbus(f.raw[std::size_t(k)], c.raw_min, c.raw_max));
      smooth.push_back(in.channel(k));
    }
    nlohmann::json fn;
    for (int k = 0; k < kRcFunctions; ++k)
      fn[remote_function_name(k)] = {{"channel", c.channel[std::size_t(k)]}, {"value", in.function(k)}};
    nlohmann::json j{{"device", dev},
                     {"protocol", hw::to_string(p)},
                     {"baud", st.baud_out},
                     {"parity", std::string(1, st.parity)},
                     {"stop_bits", st.stop_bits},
                     {"frames", dec.channel_frames()},
                     {"frames_per_second", t > 0 ? double(dec.channel_frames()) / t : 0.0},
                     {"lost_frames", in.lost_frames()},
                     {"discarded_bytes", dec.discarded_bytes()},
                     {"crc_errors", dec.crc_errors()},
                     {"link_ok", link_up(t)},
                     {"frame_lost", f.frame_lost},
                     {"failsafe", f.failsafe},
                     {"raw", raw},
                     {"normalised", norm},
                     {"smoothed", smooth},
                     {"functions", fn}};
    if (crsf) {
      j["link"] = dec.crsf().has_link() ? link_json(dec.crsf().last_link()) : nlohmann::json(nullptr);
      j["link_frames"] = dec.crsf().link_frames();
      j["other_frames"] = dec.crsf().other_frames();
    } else {
      std::array<long, hw::kSbusFooterKinds> n{};
      for (int k = 0; k < hw::kSbusFooterKinds; ++k) n[std::size_t(k)] = dec.sbus().footer_count(k);
      j["footer"] = dec.has_channels() ? nlohmann::json(f.footer) : nlohmann::json(nullptr);
      j["footers"] = footer_counts(n);
      j["telemetry_bytes"] = dec.sbus().telemetry_bytes();
      j["ch17"] = dec.sbus().last_frame().ch17;
      j["ch18"] = dec.sbus().last_frame().ch18;
    }
    print_json(j);
  }
  if (io::interrupted()) {
    set_exit_status(kExitInterrupted);
  } else if (dec.channel_frames() == 0) {
    std::fprintf(stderr, "momav remote: no %s channel frame from %s in %.1f s (wiring, baud, protocol, transmitter on?)\n",
                 crsf ? "CRSF" : "SBUS", dev.c_str(), t);
    set_exit_status(kExitAnswerNo);
  }
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "remote", "show the radio transmitter's live channels (SBUS or CRSF), or decode a raw byte log with --replay");
  c->add_option("--device", a->device, "serial device of the receiver link, e.g. /dev/ttyUSB0 (default: the remote file's)");
  c->add_option("--protocol", a->protocol, "sbus | crsf (default: the remote file's; another protocol than the file's uses its default line: crsf 420000 8N1)");
  c->add_option("--replay", a->replay, "decode this raw byte log (bytes as read off the serial port) instead of a device");
  c->add_option("--remote-config", a->remote_config, "remote file: serial settings, channel map, ranges")
      ->capture_default_str();
  c->add_flag("--direct", a->direct, "SBUS receiver wired directly: 100000 baud 8E2 (default: the remote file's serial settings)");
  c->add_option("--baud", a->baud, "serial rate (default: the remote file's or the protocol's; ExpressLRS receivers may run faster)");
  c->add_option("--duration", a->duration, "stop after this many seconds (0: until Ctrl-C)");
  c->add_option("--interval", a->interval, "seconds between printed lines")->capture_default_str();
  c->add_flag("--json", a->json, "JSON only: live: one summary at the end; --replay: every frame and the counters");
  c->callback([a] {
    if (!a->replay.empty()) {
      if (!a->device.empty()) throw InputError("", "--device/--replay", "give one of them, not both");
      replay(*a);
    } else {
      live(*a);
    }
  });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
