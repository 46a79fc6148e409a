// The monitor's web server under hostile clients, in process on loopback:
// half-open connections (connected, silent or with half a request) cannot stall
// the page's polls; a huge POST is refused without being read into memory; a
// server can be restarted on the port it just used.
#include <algorithm>
#include <gtest/gtest.h>
#include <httplib.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "monitor/monitor_server.hpp"
#include "monitor/monitor_state.hpp"

using namespace momav::monitor;

namespace {

double now_s() { return steady_now_s(); }

int connect_loopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Resident memory of this process, bytes.
long rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      long kb = 0;
      in >> kb;
      return kb * 1024;
    }
    in.ignore(1 << 20, '\n');
  }
  return -1;
}

// GET /state.json on a fresh connection; returns the seconds it took (-1 on failure).
double timed_state_get(int port) {
  httplib::Client c("127.0.0.1", port);
  c.set_connection_timeout(5, 0);
  c.set_read_timeout(5, 0);
  const double t0 = now_s();
  auto r = c.Get("/state.json");
  if (!r || r->status != 200) return -1;
  return now_s() - t0;
}

// Reads what the server sends until it closes or `timeout_s` passes.
std::string read_until_closed(int fd, double timeout_s) {
  std::string got;
  const double end = now_s() + timeout_s;
  char buf[4096];
  while (now_s() < end) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    got.append(buf, std::size_t(n));
  }
  return got;
}

struct Served {
  MonitorState state;
  std::unique_ptr<MonitorServer> server;
  explicit Served(MonitorServerOptions o = {}) {
    o.port = o.port ? o.port : 0;
    server = std::make_unique<MonitorServer>(o, state, nullptr);
    server->start();
  }
  int port() const { return server->port(); }
};

}  // namespace

TEST(MonitorServerLimits, HalfOpenConnectionsDoNotStallThePolls) {
  Served s;
  ASSERT_GT(timed_state_get(s.port()), 0);
  // Twice the 24 of a browser's worst case: silent ones and ones stopping inside their headers.
  std::vector<int> idle;
  for (int k = 0; k < 48; ++k) {
    const int fd = connect_loopback(s.port());
    ASSERT_GE(fd, 0);
    if (k % 2) {
      const char* half = "GET /state.json HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
      ASSERT_GT(::send(fd, half, std::strlen(half), MSG_NOSIGNAL), 0);
    }
    idle.push_back(fd);
  }
  double worst = 0;
  for (int k = 0; k < 10; ++k) {
    const double t = timed_state_get(s.port());
    ASSERT_GT(t, 0) << "poll " << k << " failed with 48 half-open connections";
    worst = std::max(worst, t);
  }
  EXPECT_LT(worst, 0.5) << "a poll waited behind the half-open connections";
  // The server drops them after its read time-out: each sees the connection closed.
  const double t0 = now_s();
  for (int fd : idle) {
    read_until_closed(fd, 15.0);
    ::close(fd);
  }
  EXPECT_LT(now_s() - t0, MonitorServerOptions{}.read_timeout_s + MonitorServerOptions{}.request_timeout_s + 2.0);
}

TEST(MonitorServerLimits, ConnectionsBeyondTheBoundAreRefusedAtOnce) {
  MonitorServerOptions o;
  o.max_connections = 8;
  Served s(o);
  std::vector<int> idle;
  for (int k = 0; k < o.max_connections; ++k) idle.push_back(connect_loopback(s.port()));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // all accepted and held
  // The next one is answered 503 at once instead of queueing behind them.
  const int fd = connect_loopback(s.port());
  ASSERT_GE(fd, 0);
  const char* get = "GET /state.json HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ::send(fd, get, std::strlen(get), MSG_NOSIGNAL);
  const double t0 = now_s();
  const std::string reply = read_until_closed(fd, 5.0);
  EXPECT_LT(now_s() - t0, 1.0);
  EXPECT_NE(reply.find("503"), std::string::npos) << reply;
  ::close(fd);
  for (int f : idle) ::close(f);
  // Once they are gone it serves again.
  double t = -1;
  for (int k = 0; k < 50 && t < 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    t = timed_state_get(s.port());
  }
  EXPECT_GT(t, 0);
}

TEST(MonitorServerLimits, A300MegabytePostIsRefusedWithoutBloat) {
  Served s;
  const long rss0 = rss_bytes();
  ASSERT_GT(rss0, 0);
  for (const bool chunked : {false, true}) {
    const int fd = connect_loopback(s.port());
    ASSERT_GE(fd, 0);
    const long total = 300L * 1000 * 1000;
    const std::string head = chunked ? "POST /replay?action=pause HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                       "Transfer-Encoding: chunked\r\n\r\n"
                                     : "POST /replay?action=pause HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: " +
                                           std::to_string(total) + "\r\n\r\n";
    ASSERT_EQ(::send(fd, head.data(), head.size(), MSG_NOSIGNAL), ssize_t(head.size()));
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    std::string chunk(1 << 16, 'x');
    if (chunked) {
      char h[16];
      std::snprintf(h, sizeof h, "%zx\r\n", chunk.size());
      chunk = std::string(h) + chunk + "\r\n";
    }
    long sent = 0;
    std::string reply;
    const double t0 = now_s();
    while (sent < total && now_s() < t0 + 20.0) {
      pollfd p{fd, POLLIN | POLLOUT, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      if (p.revents & POLLIN) {
        char buf[4096];
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n <= 0) break;
        reply.append(buf, std::size_t(n));
      }
      if (p.revents & (POLLERR | POLLHUP)) break;
      if (p.revents & POLLOUT) {
        const ssize_t n = ::send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL);
        if (n < 0 && errno != EAGAIN) break;
        if (n > 0) sent += n;
      }
    }
    reply += read_until_closed(fd, 2.0);
    ::close(fd);
    EXPECT_LT(sent, total / 10) << (chunked ? "chunked: " : "") << "the server read most of the body";
    EXPECT_LT(now_s() - t0, 10.0);
    EXPECT_NE(reply.find("413"), std::string::npos) << (chunked ? "chunked: " : "") << reply.substr(0, 200);
  }
  EXPECT_LT(rss_bytes() - rss0, 32L << 20) << "resident memory grew";
  EXPECT_GT(timed_state_get(s.port()), 0);
}

TEST(MonitorServerLimits, RestartsOnTheSamePortAtOnce) {
  int port = 0;
  {
    Served a;
    port = a.port();
    // Connections the server closes first leave its side in TIME_WAIT.
    for (int k = 0; k < 5; ++k) {
      const int fd = connect_loopback(port);
      const char* get = "GET /state.json HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
      ::send(fd, get, std::strlen(get), MSG_NOSIGNAL);
      EXPECT_NE(read_until_closed(fd, 3.0).find("200 OK"), std::string::npos);
      ::close(fd);
    }
  }
  MonitorServerOptions o;
  o.port = port;
  MonitorState state;
  std::unique_ptr<MonitorServer> b;
  ASSERT_NO_THROW(b = std::make_unique<MonitorServer>(o, state, nullptr));
  b->start();
  EXPECT_GT(timed_state_get(port), 0);
  // A second server on a port in use is still refused (no silent sharing).
  MonitorState other;
  EXPECT_THROW(MonitorServer(o, other, nullptr), std::exception);
}

// A client that asks for big responses and never reads them (a stuck or hostile browser tab) holds a
// server thread only until the write time-out: the polls are answered meanwhile, and the server then
// drops the connection without sending the rest.
TEST(MonitorServerLimits, AClientThatNeverReadsIsDroppedAfterTheWriteTimeOut) {
  Served s;
  httplib::Client probe("127.0.0.1", s.port());
  const auto asset = probe.Get("/three/three.min.js");
  ASSERT_TRUE(asset && asset->status == 200);
  const std::size_t one = asset->body.size();
  ASSERT_GT(one, 100000u);  // larger than the socket buffers of a reader that never reads
  std::vector<int> stuck;
  for (int k = 0; k < 8; ++k) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int small = 4096;
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);  // before connect: a small window
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(std::uint16_t(s.port()));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    std::string req;
    for (int r = 0; r < 8; ++r) req += "GET /three/three.min.js HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    ASSERT_GT(::send(fd, req.data(), req.size(), MSG_NOSIGNAL), 0);
    stuck.push_back(fd);
  }
  const double t0 = now_s();
  std::vector<double> polls;
  for (int k = 0; k < 10; ++k) {
    const double t = timed_state_get(s.port());
    ASSERT_GT(t, 0) << "poll " << k << " failed beside 8 clients that never read";
    polls.push_back(t);
  }
  std::sort(polls.begin(), polls.end());
  // Blocked by the stuck writers, a poll would wait for their write time-out (2 s); answered beside
  // them it takes milliseconds (one poll in a fresh-clone CI run took 1.0 s: the bound for every poll
  // is the time-out, the median must be quick).
  EXPECT_LT(polls[polls.size() / 2], 0.2);
  EXPECT_LT(polls.back(), MonitorServerOptions{}.write_timeout_s);
  // After the write time-out each stuck connection is closed: reading it now gives what the kernel
  // buffered, then the end, well short of the eight responses asked for.
  // (The server first fills its socket buffer, up to 4 MB on Linux loopback, then waits the time-out.)
  const double wait = 2 * MonitorServerOptions{}.write_timeout_s + 2.0 - (now_s() - t0);
  if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  for (int fd : stuck) {
    std::string got;
    bool closed = false;
    const double end = now_s() + 10.0;
    char buf[65536];
    while (now_s() < end) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) {
        closed = true;
        break;
      }
      got.append(buf, std::size_t(n));
    }
    EXPECT_TRUE(closed) << "a connection that never read was not dropped (" << got.size() << " bytes)";
    EXPECT_LT(got.size(), 8 * one);
    ::close(fd);
  }
}
