#include "monitor/telemetry_receiver.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "io/errors.hpp"

namespace momav::monitor {

TelemetryReceiver::TelemetryReceiver(const std::string& bind_ip, int port, MonitorState& state) : state_(state) {
  if (port < 0 || port > 65535) throw InputError("", "TelemetryReceiver.address", "port must be 0..65535");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) throw InputError("", "TelemetryReceiver.address", std::string("cannot create UDP socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  if (::inet_pton(AF_INET, bind_ip.c_str(), &a.sin_addr) != 1) {
    ::close(fd_);
    throw InputError("", "TelemetryReceiver.address", "not an IPv4 address: '" + bind_ip + "'");
  }
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0) {
    const int e = errno;
    ::close(fd_);
    throw InputError("", "TelemetryReceiver.address", "cannot bind UDP " + bind_ip + ":" + std::to_string(port) + ": " + std::strerror(e));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

TelemetryReceiver::~TelemetryReceiver() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

void TelemetryReceiver::start() {
  if (run_.exchange(true)) return;
  thread_ = std::thread([this] {
    std::uint8_t buf[4096];
    while (run_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      for (;;) {
        // A datagram longer than buf (10x the longest valid one) is cut to buf; its length field
        // then disagrees and it is rejected like any other malformed datagram.
        const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
        if (n < 0) break;
        state_.on_datagram(buf, std::size_t(n), steady_now_s());
      }
    }
  });
}

void TelemetryReceiver::stop() {
  if (!run_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

}  // namespace momav::monitor
