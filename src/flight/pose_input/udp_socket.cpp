#include "flight/pose_input/udp_socket.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "io/errors.hpp"

namespace momav::flight {

UdpReceiver::UdpReceiver(const std::string& what, const std::string& bind_ip, int port,
                         const std::string& group, const std::string& iface) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw InputError(what, "", std::string("cannot create UDP socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  if (::inet_pton(AF_INET, bind_ip.c_str(), &a.sin_addr) != 1) {
    ::close(fd_);
    throw InputError(what, "", "not an IPv4 address: '" + bind_ip + "'");
  }
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0) {
    const int e = errno;
    ::close(fd_);
    throw InputError(what, "", "cannot bind UDP " + bind_ip + ":" + std::to_string(port) + ": " + std::strerror(e));
  }
  if (!group.empty()) {
    ip_mreq m{};
    if (::inet_pton(AF_INET, group.c_str(), &m.imr_multiaddr) != 1 ||
        ::inet_pton(AF_INET, iface.c_str(), &m.imr_interface) != 1) {
      ::close(fd_);
      throw InputError(what, "", "bad multicast group or interface address");
    }
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) < 0) {
      const int e = errno;
      ::close(fd_);
      throw InputError(what, "", "cannot join multicast group " + group + ": " + std::strerror(e));
    }
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

UdpReceiver::~UdpReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

int UdpReceiver::receive(std::uint8_t* buf, int cap) {
  const ssize_t n = ::recv(fd_, buf, std::size_t(cap), MSG_DONTWAIT);
  return n < 0 ? -1 : int(n);
}

UdpSender::UdpSender(const std::string& host, int port) {
  static_assert(sizeof(sockaddr_in) <= sizeof(addr_));
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw InputError("udp sender", "", std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    ::close(fd_);
    throw InputError("udp sender", "", "not an IPv4 address: '" + host + "'");
  }
  std::memcpy(addr_, &a, sizeof a);
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSender::send(const std::uint8_t* data, int n) {
  return ::sendto(fd_, data, std::size_t(n), 0, reinterpret_cast<const sockaddr*>(addr_), sizeof(sockaddr_in)) == n;
}

}  // namespace momav::flight
