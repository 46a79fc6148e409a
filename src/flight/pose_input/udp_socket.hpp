#pragma once
// Minimal non-blocking UDP sockets for the pose sources (POSIX).
#include <cstdint>
#include <string>

namespace momav::flight {

class UdpReceiver {
 public:
  // Binds to bind_ip:port (port 0 = any free port; see port()). With a
  // multicast group (e.g. NatNet's 239.255.42.99) the socket joins it on
  // interface_ip. Throws InputError naming `what` on failure.
  UdpReceiver(const std::string& what, const std::string& bind_ip, int port, const std::string& multicast_group = "",
              const std::string& interface_ip = "0.0.0.0");
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  // Bytes of the next datagram, or -1 when none is waiting. Never blocks.
  int receive(std::uint8_t* buf, int capacity);
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
};

class UdpSender {
 public:
  UdpSender(const std::string& host_ip, int port);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  bool send(const std::uint8_t* data, int n);

 private:
  int fd_ = -1;
  unsigned char addr_[16] = {};  // sockaddr_in
};

}  // namespace momav::flight
