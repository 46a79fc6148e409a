#include "monitor/monitor_server.hpp"

#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::monitor {

namespace {

std::string slurp(const std::string& path, const std::string& hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read monitor asset" + hint);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

// A bind first, with the listener's own options, so that "in use" comes with the system's reason.
void require_free_tcp_port(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);  // TIME_WAIT is fine, a listener is not
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  const int e = errno;
  ::close(fd);
  if (!ok) throw InputError("", "MonitorServerOptions.port", "cannot bind 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(e));
}

// A socket stream with the server's time limits: every read waits at most
// read_timeout_s and never past the current request's deadline; every write
// waits at most write_timeout_s. Reads are buffered (httplib reads request
// lines a byte at a time).
class LimitedSocketStream final : public httplib::Stream {
 public:
  LimitedSocketStream(int fd, const MonitorServerOptions& o) : fd_(fd), o_(o) {}
  void start_request() { deadline_s_ = steady_now_s() + o_.request_timeout_s; }
  bool buffered() const { return pos_ < len_; }

  bool is_readable() const override { return buffered() || wait(POLLIN, read_wait_s()); }
  bool is_writable() const override { return wait(POLLOUT, o_.write_timeout_s); }
  ssize_t read(char* ptr, size_t size) override {
    if (!buffered()) {
      if (!wait(POLLIN, read_wait_s())) return -1;
      const ssize_t n = ::recv(fd_, buf_, sizeof buf_, 0);
      if (n <= 0) return n;
      pos_ = 0;
      len_ = std::size_t(n);
    }
    const std::size_t n = std::min(size, len_ - pos_);
    std::memcpy(ptr, buf_ + pos_, n);
    pos_ += n;
    return ssize_t(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    return ::send(fd_, ptr, size, MSG_NOSIGNAL);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { address(::getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address(::getsockname, ip, port); }
  socket_t socket() const override { return fd_; }

 private:
  double read_wait_s() const { return std::min(o_.read_timeout_s, deadline_s_ - steady_now_s()); }
  bool wait(short events, double timeout_s) const {
    if (!(timeout_s > 0)) return false;
    pollfd p{fd_, events, 0};
    int r;
    do r = ::poll(&p, 1, int(std::ceil(timeout_s * 1e3)));
    while (r < 0 && errno == EINTR);
    return r > 0 && (p.revents & (events | POLLHUP | POLLERR));
  }
  template <class F>
  void address(F f, std::string& ip, int& port) const {
    sockaddr_in a{};
    socklen_t n = sizeof a;
    ip.clear();
    port = 0;
    if (f(fd_, reinterpret_cast<sockaddr*>(&a), &n) != 0 || a.sin_family != AF_INET) return;
    char s[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &a.sin_addr, s, sizeof s);
    ip = s;
    port = ntohs(a.sin_port);
  }

  int fd_;
  const MonitorServerOptions& o_;
  double deadline_s_ = 0;
  char buf_[4096];
  std::size_t pos_ = 0, len_ = 0;
};

// Set by the pre-routing check of a request it refused (its body unread): the
// connection is closed after the answer instead of parsing the body as a request.
thread_local bool t_drop_connection = false;

// Closes after sending: half-close, then read and discard what the client still
// sends for a moment, so the answer is not lost to a reset on unread data.
void lingering_close(int fd) {
  ::shutdown(fd, SHUT_WR);
  const double end = steady_now_s() + 0.2;
  char sink[4096];
  long drained = 0;
  while (drained < (1L << 20)) {
    const double left = end - steady_now_s();
    if (!(left > 0)) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, int(std::ceil(left * 1e3))) <= 0) break;
    const ssize_t n = ::recv(fd, sink, sizeof sink, 0);
    if (n <= 0) break;
    drained += n;
  }
  ::close(fd);
}

// cpp-httplib's server with its connection handling replaced by one with the
// limits above (process_and_close_socket is httplib's per-connection hook; a
// worker pool of max_connections + spare threads runs it, so a refusal never
// waits for a worker).
class LimitedServer final : public httplib::Server {
 public:
  explicit LimitedServer(const MonitorServerOptions& o) : o_(o) {
    const int workers = std::max(1, o_.max_connections) + kSpareWorkers;
    new_task_queue = [workers] { return new httplib::ThreadPool(std::size_t(workers)); };
    set_socket_options([](socket_t fd) {
      const int one = 1;
      ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    });
  }

  // cpp-httplib listens with a backlog of 5 (in Debian's library build, where its
  // CPPHTTPLIB_LISTEN_BACKLOG cannot be changed): a burst of connections (a browser's, or many
  // half-open ones) overflows it, the kernel drops the next SYN and the client retries it after 1 s:
  // a poll that waits 1 s. Listening again on the bound socket raises the backlog.
  void widen_backlog(int backlog) {
    if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, backlog);
  }

 private:
  static constexpr int kSpareWorkers = 4;
  static constexpr int kKeepAliveRequests = 100;

  bool process_and_close_socket(socket_t fd) override {
    if (open_.fetch_add(1) >= o_.max_connections) {
      static const char busy[] =
          "HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nRetry-After: 1\r\nConnection: close\r\n\r\n";
      ::send(fd, busy, sizeof busy - 1, MSG_NOSIGNAL | MSG_DONTWAIT);
      lingering_close(fd);
      --open_;
      return true;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    LimitedSocketStream strm(fd, o_);
    for (int k = 0; k < kKeepAliveRequests; ++k) {
      if (!strm.buffered() && !wait_for_request(fd)) break;
      strm.start_request();
      t_drop_connection = false;
      bool closed = false;
      const bool ok = process_request(strm, k + 1 == kKeepAliveRequests, closed, [](httplib::Request&) {});
      if (!ok || closed || t_drop_connection) break;
    }
    lingering_close(fd);
    --open_;
    return true;
  }

  // Idle between requests: at most read_timeout_s, and not past the server's stop.
  bool wait_for_request(int fd) const {
    const double end = steady_now_s() + o_.read_timeout_s;
    while (svr_sock_ != INVALID_SOCKET) {
      const double left = end - steady_now_s();
      if (!(left > 0)) return false;
      pollfd p{fd, POLLIN, 0};
      const int r = ::poll(&p, 1, int(std::ceil(std::min(left, 0.05) * 1e3)));
      if (r > 0) return true;
      if (r < 0 && errno != EINTR) return false;
    }
    return false;
  }

  const MonitorServerOptions o_;
  std::atomic<int> open_{0};
};

void send_json(httplib::Response& res, const nlohmann::json& j) {
  res.set_header("Cache-Control", "no-store");
  res.set_content(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

std::string fmt_limit(std::size_t max_body) {
  return "request body must have a Content-Length of at most " + std::to_string(max_body) + " bytes";
}

}  // namespace

MonitorServer::MonitorServer(const MonitorServerOptions& o, MonitorState& state, ReplayPlayer* replay)
    : state_(state), replay_(replay) {
  if (o.port < 0 || o.port > 65535) throw InputError("", "MonitorServerOptions.port", "port must be 0..65535");
  if (o.max_connections < 1 || !(o.read_timeout_s > 0) || !(o.write_timeout_s > 0) || !(o.request_timeout_s > 0))
    throw InputError("", "MonitorServerOptions.port", "server limits must be positive");
  // A response leaves as headers then body; with Nagle's algorithm the body waits for the
  // client's delayed ACK of the headers (up to 40 ms on Linux loopback) on every poll:
  // LimitedServer sets TCP_NODELAY on every connection.
  srv_ = std::make_unique<LimitedServer>(o);
  srv_->set_payload_max_length(o.max_body_bytes);
  const std::size_t max_body = o.max_body_bytes;
  srv_->set_pre_routing_handler([max_body](const httplib::Request& req, httplib::Response& res) {
    // Debian's cpp-httplib is built with brotli and compresses whenever the client accepts it, at
    // brotli's slowest quality: 5.6 s for three.min.js on this machine. On localhost plain is faster.
    const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");  // the request object is httplib's own, non-const
    // A body is refused before it is read: too long, chunked or of unknown length (httplib 0.11
    // would read the last two into memory without limit, and skip through a long one).
    if (req.method == "POST" || req.method == "PUT" || req.method == "PATCH") {
      const bool chunked = req.has_header("Transfer-Encoding");
      const bool known = req.has_header("Content-Length");
      const unsigned long long len = known ? std::strtoull(req.get_header_value("Content-Length").c_str(), nullptr, 10) : 0;
      if (chunked || !known || len > max_body) {
        res.status = !known && !chunked ? 411 : 413;
        res.set_header("Connection", "close");
        send_json(res, {{"error", fmt_limit(max_body)}});
        t_drop_connection = true;
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  const std::string web = o.web_dir.empty() ? env_or("MOMAV_MONITOR_WEB", io::source_dir() + "/src/monitor/web") : o.web_dir;
  const std::string three = o.three_dir.empty() ? env_or("MOMAV_THREE_DIR", "/usr/share/javascript/three") : o.three_dir;
  const std::string three_hint = " (three.js: Debian package libjs-three, installed by scripts/setup.sh)";
  struct Asset {
    std::string url, type, body;
  };
  auto assets = std::make_shared<std::vector<Asset>>(std::vector<Asset>{
      {"/", "text/html; charset=utf-8", slurp(web + "/index.html", "")},
      {"/monitor.js", "text/javascript", slurp(web + "/monitor.js", "")},
      {"/plots.js", "text/javascript", slurp(web + "/plots.js", "")},
      {"/view3d.js", "text/javascript", slurp(web + "/view3d.js", "")},
      {"/monitor.css", "text/css", slurp(web + "/monitor.css", "")},
      {"/three/three.min.js", "text/javascript", slurp(three + "/three.min.js", three_hint)},
      {"/three/OrbitControls.js", "text/javascript",
       slurp(three + "/examples/js/controls/OrbitControls.js", three_hint)},
  });
  for (std::size_t k = 0; k < assets->size(); ++k) {
    srv_->Get((*assets)[k].url, [assets, k](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_content((*assets)[k].body, (*assets)[k].type.c_str());
    });
  }
  srv_->Get("/index.html", [assets](const httplib::Request&, httplib::Response& res) {
    res.set_content((*assets)[0].body, (*assets)[0].type.c_str());
  });
  auto airframe = std::make_shared<nlohmann::json>(o.airframe);
  srv_->Get("/airframe.json", [airframe](const httplib::Request&, httplib::Response& res) { send_json(res, *airframe); });
  srv_->Get("/state.json", [this](const httplib::Request&, httplib::Response& res) {
    send_json(res, state_.state_json(steady_now_s()));
  });
  srv_->Get("/frames.json", [this](const httplib::Request& req, httplib::Response& res) {
    long after = -1;
    if (req.has_param("after")) after = std::strtol(req.get_param_value("after").c_str(), nullptr, 10);
    send_json(res, state_.frames_json(after, steady_now_s()));
  });
  srv_->Post("/replay", [this](const httplib::Request& req, httplib::Response& res) {
    if (!replay_) {
      res.status = 404;
      send_json(res, {{"error", "not in replay mode"}});
      return;
    }
    const std::string action = req.has_param("action") ? req.get_param_value("action") : "";
    if (action == "pause")
      replay_->pause();
    else if (action == "play")
      replay_->play();
    else if (action == "seek" && req.has_param("t"))
      replay_->seek(std::strtod(req.get_param_value("t").c_str(), nullptr));
    else {
      res.status = 400;
      send_json(res, {{"error", "expected action=pause|play|seek&t=S"}});
      return;
    }
    send_json(res, replay_->info());
  });
  if (o.port == 0) {
    port_ = srv_->bind_to_any_port("127.0.0.1");
    if (port_ <= 0) throw InputError("", "MonitorServerOptions.port", "cannot bind 127.0.0.1 to any port");
  } else {
    require_free_tcp_port(o.port);
    if (!srv_->bind_to_port("127.0.0.1", o.port))
      throw InputError("", "MonitorServerOptions.port", "cannot bind 127.0.0.1:" + std::to_string(o.port) + " (in use?)");
    port_ = o.port;
  }
  static_cast<LimitedServer&>(*srv_).widen_backlog(256);
}

MonitorServer::~MonitorServer() { stop(); }

void MonitorServer::start() {
  if (thread_.joinable()) return;
  thread_ = std::thread([this] { srv_->listen_after_bind(); });
}

void MonitorServer::stop() {
  if (!thread_.joinable()) return;
  srv_->stop();
  thread_.join();
}

}  // namespace momav::monitor
