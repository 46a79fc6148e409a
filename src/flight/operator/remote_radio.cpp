#include "flight/operator/remote_radio.hpp"

#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace momav::flight {

RadioFrame to_radio_frame(const hw::RadioChannelFrame& f, const RemoteConfig& c) {
  RadioFrame r;
  for (int k = 0; k < 16; ++k) r.value[std::size_t(k)] = hw::normalise_sbus(f.raw[std::size_t(k)], c.raw_min, c.raw_max);
  r.frame_lost = f.frame_lost;
  r.failsafe = f.failsafe;
  return r;
}

ReceiverStream::ReceiverStream(const RemoteConfig& c) : c_(c), dec_(c.protocol) {
  dec_.set_callbacks(
      [](const hw::RadioChannelFrame& f, void* u) {
        auto* self = static_cast<ReceiverStream*>(u);
        if (self->sink_) self->sink_->on_frame(self->now_, to_radio_frame(f, self->c_));
      },
      [](const hw::CrsfLinkStatistics& s, void* u) {
        auto* self = static_cast<ReceiverStream*>(u);
        if (self->sink_) self->sink_->on_link_quality(s.uplink_link_quality_pct);
      },
      this);
}

void ReceiverStream::push(double now, RemoteInput& in, const std::uint8_t* data, std::size_t n) {
  sink_ = &in;
  now_ = now;
  dec_.push(data, n);
  sink_ = nullptr;
}

SerialRadio::SerialRadio(const std::string& device, const RemoteConfig& c)
    : c_(c), port_(std::make_unique<hw::SerialPort>(device, c.serial)), stream_(c) {}

SerialRadio::~SerialRadio() = default;

void SerialRadio::record_to(const std::string& path) {
  log_ = std::make_unique<io::AtomicFile>(path);  // InputError naming the path when it cannot
  log_path_ = path;
}

long SerialRadio::finish_recording() {
  if (!log_) return 0;
  try {
    log_->commit();
  } catch (const std::exception& e) {
    log_.reset();
    throw InputError(log_path_, "", std::string("cannot write the radio byte log: ") + e.what());
  }
  log_.reset();
  return logged_;
}

void SerialRadio::poll(double now, RemoteInput& in) {
  std::uint8_t buf[256];
  for (int k = 0; k < 16; ++k) {  // bounded: at most 4 kB per tick
    const int n = port_->read(buf, sizeof buf);
    if (n < 0) {
      ++read_errors_;  // a read error is a missing frame; the link time-out handles it
      break;
    }
    if (n == 0) break;
    if (log_) {
      log_->stream().write(reinterpret_cast<const char*>(buf), n);
      logged_ += n;
    }
    stream_.push(now, in, buf, std::size_t(n));
  }
}

}  // namespace momav::flight
