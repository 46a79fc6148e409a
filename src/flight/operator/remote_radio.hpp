#pragma once
// The transmitter through a receiver on a serial port, SBUS or CRSF (the
// remote file's `protocol`; serial_port.hpp + hardware/radio_stream.hpp):
// every poll reads what is waiting (non-blocking), decodes frames,
// normalises the channels with the remote file's raw range and hands CRSF's
// link quality to the RemoteInput (link quality 0 ends the link). With
// record_to() every byte read is also written to a radio byte log
// (hardware/radio_byte_log.hpp: `momav fly --remote-log FILE`).
#include <memory>
#include <string>

#include "flight/operator/remote_input.hpp"
#include "hardware/radio_stream.hpp"
#include "hardware/serial_port.hpp"

namespace momav::io {
class AtomicFile;
}

namespace momav::flight {

RadioFrame to_radio_frame(const hw::RadioChannelFrame& f, const RemoteConfig& c);

// Receiver bytes of the remote file's protocol into a RemoteInput (shared by
// the serial radio and the byte-log replay).
class ReceiverStream {
 public:
  explicit ReceiverStream(const RemoteConfig& c);
  ReceiverStream(const ReceiverStream&) = delete;
  ReceiverStream& operator=(const ReceiverStream&) = delete;
  void push(double now_s, RemoteInput& in, const std::uint8_t* data, std::size_t n);
  const hw::RadioStreamDecoder& decoder() const { return dec_; }

 private:
  const RemoteConfig& c_;
  hw::RadioStreamDecoder dec_;
  RemoteInput* sink_ = nullptr;
  double now_ = 0;
};

class SerialRadio final : public RadioSource {
 public:
  // Opens `device` with the remote file's serial settings (InputError when it cannot).
  SerialRadio(const std::string& device, const RemoteConfig& c);
  ~SerialRadio() override;
  void poll(double now_s, RemoteInput& in) override;
  const char* name() const override { return hw::to_string(c_.protocol); }
  const hw::RadioStreamDecoder& decoder() const { return stream_.decoder(); }
  const hw::SerialPort& port() const { return *port_; }
  bool port_wait(double timeout_s) { return port_->wait_readable(timeout_s); }
  int read_errors() const { return read_errors_; }

  // Records every byte read from now on to `path` (InputError when it cannot
  // be created); the file appears, complete, at finish_recording() (written
  // to a temporary file and renamed: never half-written).
  void record_to(const std::string& path);
  // Returns the bytes recorded; throws InputError naming the file when it could not be written.
  long finish_recording();

 private:
  const RemoteConfig& c_;
  std::unique_ptr<hw::SerialPort> port_;
  ReceiverStream stream_;
  std::unique_ptr<io::AtomicFile> log_;
  std::string log_path_;
  long logged_ = 0;
  int read_errors_ = 0;
};

}  // namespace momav::flight
