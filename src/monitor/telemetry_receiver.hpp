#pragma once
// The monitor's UDP socket: a thread that receives telemetry datagrams on
// bind_ip:port (port 0 = any free port) and hands each to the MonitorState,
// which counts and ignores anything that is not a valid datagram.
#include <atomic>
#include <string>
#include <thread>

#include "monitor/monitor_state.hpp"

namespace momav::monitor {

class TelemetryReceiver {
 public:
  // Binds at once (throws InputError naming --listen on failure).
  TelemetryReceiver(const std::string& bind_ip, int port, MonitorState& state);
  ~TelemetryReceiver();
  TelemetryReceiver(const TelemetryReceiver&) = delete;
  TelemetryReceiver& operator=(const TelemetryReceiver&) = delete;
  void start();
  void stop();
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  MonitorState& state_;
  std::atomic<bool> run_{false};
  std::thread thread_;
};

}  // namespace momav::monitor
