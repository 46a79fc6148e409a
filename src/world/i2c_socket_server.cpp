#include "world/i2c_socket_server.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <vector>

#include "io/errors.hpp"
#include "world/i2c_world_protocol.hpp"

namespace momav::world {

I2cSocketServer::I2cSocketServer(const std::string& path, hw::I2cBus& bus, std::mutex& m, std::function<double()> now)
    : path_(path), bus_(bus), mutex_(m), now_(std::move(now)) {
  last_write_s_.fill(-1.0);
  sockaddr_un a{};
  if (path.empty() || path.size() >= sizeof a.sun_path) throw InputError("", "WorldOptions.i2c_path", "socket path empty or too long");
  listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw InputError(path, "", "cannot create a local socket");
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  ::unlink(path.c_str());
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 || ::listen(listen_fd_, 4) < 0) {
    const int e = errno;
    ::close(listen_fd_);
    throw InputError(path, "", std::string("cannot listen: ") + std::strerror(e));
  }
  thread_ = std::thread([this] { serve(); });
}

I2cSocketServer::~I2cSocketServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  ::unlink(path_.c_str());
}

void I2cSocketServer::yield_to_transfers(double max_s) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(max_s));
  while (waiting_.load() > 0 && std::chrono::steady_clock::now() < end) std::this_thread::yield();
}

double I2cSocketServer::lock_wait_quantile_s(double q) const {
  if (waits_ == 0) return 0;
  const long want = std::max(1L, long(std::ceil(q * double(waits_))));
  long seen = 0;
  for (int k = 0; k < kWaitBins; ++k)
    if ((seen += wait_hist_[std::size_t(k)]) >= want) return 1e-5 * (k + 1);
  return 1e-5 * kWaitBins;
}

void I2cSocketServer::serve() {
  std::vector<pollfd> fds{{listen_fd_, POLLIN, 0}};
  std::uint8_t req[kI2cRequestHeader + kI2cMaxTransfer], rep[kI2cReplyHeader + kI2cMaxTransfer];
  while (!stop_) {
    for (auto& p : fds) p.revents = 0;
    if (::poll(fds.data(), nfds_t(fds.size()), 50) <= 0) continue;
    if (fds[0].revents & POLLIN) {
      const int c = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (c >= 0) {
        fds.push_back({c, POLLIN, 0});
        ++clients_;
      }
    }
    for (std::size_t k = 1; k < fds.size(); ++k) {
      if (!fds[k].revents) continue;
      const ssize_t n = (fds[k].revents & POLLIN) ? ::recv(fds[k].fd, req, sizeof req, 0) : 0;
      if (n < kI2cRequestHeader) {  // closed (the flight process ended or was killed)
        ::close(fds[k].fd);
        fds.erase(fds.begin() + long(k));
        --k;
        continue;
      }
      const char op = char(req[0]);
      const std::uint8_t addr = req[1];
      const int len = req[2] | (req[3] << 8);
      std::int32_t result = -EINVAL;
      int out = 0;
      if (len <= kI2cMaxTransfer) {
        const auto w0 = std::chrono::steady_clock::now();
        ++waiting_;
        std::lock_guard<std::mutex> lock(mutex_);
        --waiting_;
        const double wait = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        ++wait_hist_[std::size_t(std::clamp(int(wait * 1e5), 0, kWaitBins - 1))];
        ++waits_;
        max_wait_s_ = std::max(max_wait_s_, wait);
        if (op == kI2cWrite && n >= kI2cRequestHeader + len) {
          result = bus_.write(addr, req + kI2cRequestHeader, len);
          if (result == len) last_write_s_[addr & 0x7F] = now_();
        } else if (op == kI2cRead) {
          result = bus_.read(addr, rep + kI2cReplyHeader, len);
          out = result > 0 ? result : 0;
        } else if (op == kI2cQuick) {
          result = bus_.probe(addr) ? 0 : -ENXIO;
        }
      }
      ++transfers_;
      std::memcpy(rep, &result, 4);
      ::send(fds[k].fd, rep, std::size_t(kI2cReplyHeader + out), MSG_NOSIGNAL);
    }
  }
  for (std::size_t k = 1; k < fds.size(); ++k) ::close(fds[k].fd);
}

}  // namespace momav::world
