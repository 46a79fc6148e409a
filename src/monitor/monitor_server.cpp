#include "monitor/monitor_server.hpp"

#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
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

// cpp-httplib binds with SO_REUSEPORT, so a second monitor on the same port would silently
// share it; a plain bind first tells "in use" apart.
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
  if (!ok) throw InputError("", "--http", "cannot bind 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(e));
}

void send_json(httplib::Response& res, const nlohmann::json& j) {
  res.set_header("Cache-Control", "no-store");
  res.set_content(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

}  // namespace

MonitorServer::MonitorServer(const MonitorServerOptions& o, MonitorState& state, ReplayPlayer* replay)
    : srv_(std::make_unique<httplib::Server>()), state_(state), replay_(replay) {
  // A browser keeps up to 6 connections open (each holds a worker until its keep-alive
  // times out); with the default 8 workers a page and a script could wait seconds.
  srv_->new_task_queue = [] { return new httplib::ThreadPool(24); };
  srv_->set_keep_alive_timeout(2);
  // A response leaves as headers then body; with Nagle's algorithm the body waits for the
  // client's delayed ACK of the headers (up to 40 ms on Linux loopback) on every poll.
  srv_->set_tcp_nodelay(true);
  // Debian's cpp-httplib is built with brotli and compresses whenever the client accepts it, at
  // brotli's slowest quality: 5.6 s for three.min.js on this machine. On localhost plain is faster.
  srv_->set_pre_routing_handler([](const httplib::Request& req, httplib::Response&) {
    const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");  // the request object is httplib's own, non-const
    return httplib::Server::HandlerResponse::Unhandled;
  });
  if (o.port < 0 || o.port > 65535) throw InputError("", "--http", "port must be 0..65535");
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
    if (port_ <= 0) throw InputError("", "--http", "cannot bind 127.0.0.1 to any port");
  } else {
    require_free_tcp_port(o.port);
    if (!srv_->bind_to_port("127.0.0.1", o.port))
      throw InputError("", "--http", "cannot bind 127.0.0.1:" + std::to_string(o.port) + " (in use?)");
    port_ = o.port;
  }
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
