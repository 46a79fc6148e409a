// The page in a real browser: Debian's headless chromium loads the monitor
// while a simulated flight streams into it, and two screenshots (DevTools
// protocol over --remote-debugging-pipe) are checked: the 3D view and the
// plots are drawn and both change between the screenshots. The Network domain
// logs every request the page makes: all must go to the monitor on 127.0.0.1
// (the host resolver also maps every other name to nothing). Skipped when
// chromium is not installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "process.hpp"
#include "render/image.hpp"
#include "test_support.hpp"

using namespace momav;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string find_chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  return "";
}

std::string base64_decode(const std::string& in) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  int bits = 0;
  unsigned acc = 0;  // only its low 14 bits matter (a signed int would overflow: UBSan)
  for (char c : in) {
    const int v = val(c);
    if (v < 0) continue;
    acc = ((acc << 6) | unsigned(v)) & 0x3FFFu;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xFF));
    }
  }
  return out;
}

// The DevTools protocol over chromium's --remote-debugging-pipe (fd 3 in, fd 4 out; NUL-separated JSON).
class Cdp {
 public:
  Cdp(int to_browser, int from_browser) : out_(to_browser), in_(from_browser) {}
  json call(const std::string& method, const json& params = json::object(), const std::string& session = "",
            double timeout_s = 10) {
    const int id = next_id_++;
    json m = {{"id", id}, {"method", method}, {"params", params}};
    if (!session.empty()) m["sessionId"] = session;
    const std::string s = m.dump() + std::string(1, '\0');
    if (::write(out_, s.data(), s.size()) != ssize_t(s.size())) return {{"error", "write failed"}};
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      auto msg = next(0.2);
      if (!msg) continue;
      if (msg->contains("id") && (*msg)["id"] == id) return *msg;
    }
    return {{"error", "timeout waiting for " + method}};
  }
  // Reads and keeps events for `seconds`.
  void pump(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) next(0.05);
  }
  std::vector<json> events;

 private:
  std::optional<json> next(double timeout_s) {
    for (;;) {
      const auto z = buf_.find('\0');
      if (z != std::string::npos) {
        json m = json::parse(buf_.substr(0, z), nullptr, false);
        buf_.erase(0, z + 1);
        if (m.is_discarded()) continue;
        if (m.contains("method")) events.push_back(m);
        return m;
      }
      pollfd p{in_, POLLIN, 0};
      if (::poll(&p, 1, int(timeout_s * 1000)) <= 0) return std::nullopt;
      char b[65536];
      const ssize_t n = ::read(in_, b, sizeof b);
      if (n <= 0) return std::nullopt;
      buf_.append(b, std::size_t(n));
    }
  }
  int out_, in_;
  int next_id_ = 1;
  std::string buf_;
};

struct Rect {
  int x, y, w, h;
};

bool saturated(const std::uint8_t* p) {
  const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
  return mx - mn > 60;
}

// Pixels of r that are not the 3D view's clear colour (0x0d1014).
long not_background(const render::RgbaImage& img, const Rect& r) {
  long n = 0;
  for (int y = r.y; y < r.y + r.h && y < img.height; ++y)
    for (int x = r.x; x < r.x + r.w && x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      if (std::abs(p[0] - 0x0d) + std::abs(p[1] - 0x10) + std::abs(p[2] - 0x14) > 30) ++n;
    }
  return n;
}

long colored(const render::RgbaImage& img, const Rect& r) {
  long n = 0;
  for (int y = r.y; y < r.y + r.h && y < img.height; ++y)
    for (int x = r.x; x < r.x + r.w && x < img.width; ++x) n += saturated(img.at(x, y));
  return n;
}

long differing(const render::RgbaImage& a, const render::RgbaImage& b, const Rect& r) {
  long n = 0;
  for (int y = r.y; y < r.y + r.h && y < a.height && y < b.height; ++y)
    for (int x = r.x; x < r.x + r.w && x < a.width && x < b.width; ++x) {
      const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) ++n;
    }
  return n;
}

}  // namespace

TEST(MonitorBrowser, HeadlessChromiumDrawsTheLivePageAndStaysOnLocalhost) {
  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup.sh installs it); test skipped";
  const fs::path dir = fs::temp_directory_path() / ("momav_browser_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "profile");

  test::MonitorProcess mon(dir.string(), {"--listen", "0"});
  ASSERT_GT(mon.http, 0) << test::read_text(mon.err);
  test::Child fly({MOMAV_EXE, "fly", "--sim", "--trajectory", "orientation-sweep", "--rest", "0.3", "--duration", "40",
                   "--telemetry", "udp://127.0.0.1:" + std::to_string(mon.udp), "--no-log", "--hardware", test::repo_dir() + "/configs/hardware/momav.yaml"},
                  (dir / "fly.out").string(), (dir / "fly.err").string());

  // Pipes for the DevTools protocol, moved to high fds so the child's dup2 to 3 and 4 cannot clobber them.
  int to_b[2], from_b[2];
  ASSERT_EQ(::pipe2(to_b, O_CLOEXEC), 0);
  ASSERT_EQ(::pipe2(from_b, O_CLOEXEC), 0);
  auto high = [](int fd) {
    const int h = ::fcntl(fd, F_DUPFD_CLOEXEC, 100);
    ::close(fd);
    return h;
  };
  for (int* fd : {&to_b[0], &to_b[1], &from_b[0], &from_b[1]}) *fd = high(*fd);
  const std::string url = "http://127.0.0.1:" + std::to_string(mon.http) + "/";
  const auto t_start = std::chrono::steady_clock::now();
  test::Child browser({chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                       "--disable-background-networking", "--disable-component-update", "--disable-sync",
                       "--user-data-dir=" + (dir / "profile").string(), "--remote-debugging-pipe",
                       "--window-size=1280,800", "--no-proxy-server", "--disable-background-timer-throttling",
                       "--disable-renderer-backgrounding", "--disable-backgrounding-occluded-windows",
                       "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost, EXCLUDE 127.0.0.1",
                       "about:blank"},
                      (dir / "chromium.out").string(), (dir / "chromium.err").string(),
                      {{3, to_b[0]}, {4, from_b[1]}});
  ::close(to_b[0]);
  ::close(from_b[1]);
  Cdp cdp(to_b[1], from_b[0]);

  const json targets = cdp.call("Target.getTargets", json::object(), "", 20);
  ASSERT_TRUE(targets.contains("result")) << targets.dump() << test::read_text((dir / "chromium.err").string());
  std::string target;
  for (const auto& t : targets["result"]["targetInfos"])
    if (t["type"] == "page") target = t["targetId"];
  if (target.empty()) target = cdp.call("Target.createTarget", {{"url", "about:blank"}})["result"]["targetId"];
  const json att = cdp.call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}});
  ASSERT_TRUE(att.contains("result")) << att.dump();
  const std::string session = att["result"]["sessionId"];
  const bool network_log = std::getenv("MOMAV_MONITOR_NO_NETLOG") == nullptr;  // for timing the page alone
  if (network_log) cdp.call("Network.enable", json::object(), session);
  cdp.call("Page.enable", json::object(), session);
  cdp.call("Runtime.enable", json::object(), session);
  cdp.call("Page.bringToFront", json::object(), session);
  cdp.call("Emulation.setFocusEmulationEnabled", {{"enabled", true}}, session);
  cdp.call("Page.navigate", {{"url", url}}, session);

  auto eval = [&](const std::string& expr) {
    const json r = cdp.call("Runtime.evaluate", {{"expression", expr}, {"returnByValue", true}}, session);
    return r.contains("result") && r["result"].contains("result") ? r["result"]["result"].value("value", json())
                                                                   : json();
  };
  // Wait until the page shows the live stream and has a few seconds of plot history.
  std::string status;
  for (int k = 0; k < 150 && status != "LIVE"; ++k) {
    cdp.pump(0.1);
    const json v = eval("document.getElementById('status').textContent");
    status = v.is_string() ? v.get<std::string>() : "";
  }
  ASSERT_EQ(status, "LIVE") << test::read_text(mon.err) << test::read_text((dir / "fly.err").string());
  cdp.pump(1.0);
  const json rects = eval(
      "JSON.stringify([document.getElementById('c3d')].concat(Array.from(document.querySelectorAll('canvas.plot')))"
      ".map(c => { const r = c.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; }))");
  ASSERT_TRUE(rects.is_string());
  std::vector<Rect> r;
  for (const auto& a : json::parse(rects.get<std::string>()))
    r.push_back({int(a[0].get<double>()), int(a[1].get<double>()), int(a[2].get<double>()), int(a[3].get<double>())});
  ASSERT_EQ(r.size(), 11u);  // the 3D view and ten plots

  auto shot = [&](const std::string& name) {
    const json s = cdp.call("Page.captureScreenshot", {{"format", "png"}}, session, 20);
    EXPECT_TRUE(s.contains("result")) << s.dump().substr(0, 300);
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << base64_decode(s["result"].value("data", ""));
    return render::read_png(path);
  };
  const render::RgbaImage a = shot("a.png");
  cdp.pump(1.5);
  const render::RgbaImage b = shot("b.png");
  if (const char* keep = std::getenv("MOMAV_MONITOR_SCREENSHOT")) fs::copy_file(dir / "b.png", keep, fs::copy_options::overwrite_existing);
  // Update rate and datagram-to-screen latency as the page measured them (printed, not asserted:
  // speed is measured on a quiet machine, see docs/monitor.md).
  const json stats = eval(
      "(() => { const s = window.monitorStats, a = s.ages.slice().sort((x, y) => x - y);"
      " const t = s.liveTimes; return JSON.stringify({live_hz: t.length > 1 ? 1000 * (t.length - 1) / (t[t.length - 1] - t[0]) : 0, n: a.length,"
      " fetch_ms: s.fetchMs, draw_ms: s.drawMs, render3d_ms: s.render3dMs, p50: a[Math.floor(a.length / 2)], p95: a[Math.floor(a.length * 0.95)], max: a[a.length - 1]}); })()");
  std::printf("page: %s\n", stats.is_string() ? stats.get<std::string>().c_str() : "?");
  cdp.call("Browser.close");
  browser.wait(5.0);
  fly.stop();
  mon.child->stop();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  for (const auto& e : cdp.events)
    if (e["method"] == "Runtime.exceptionThrown") ADD_FAILURE() << "page error: " << e["params"].dump().substr(0, 600);
  ASSERT_GE(a.width, 1000);
  ASSERT_GE(a.height, 600);
  // The 3D view: drone, ghost, grid, arrows drawn over a good part of it, and moving.
  const Rect v = r[0];
  const long area = long(v.w) * v.h;
  EXPECT_GT(not_background(a, v), area / 100) << "3D view looks empty";
  EXPECT_GT(colored(a, v), 200) << "no coloured arm disks or arrows in the 3D view";
  EXPECT_GT(differing(a, b, v), 100) << "3D view did not change between the screenshots";
  // Every plot has coloured data lines in its data area (below the title/legend row), and they scroll.
  long plot_diff = 0;
  int drawn = 0;
  for (std::size_t k = 1; k < r.size(); ++k) {
    const Rect d{r[k].x + 46, r[k].y + 18, r[k].w - 52, r[k].h - 36};
    if (colored(b, d) > 30) ++drawn;
    plot_diff += differing(a, b, d);
  }
  EXPECT_EQ(drawn, 10) << "some plots have no data lines";
  EXPECT_GT(plot_diff, 1000) << "plots did not change between the screenshots";

  // Every request of the page went to the monitor.
  int requests = 0;
  bool got_three = false, got_frames = false;
  for (const auto& e : cdp.events) {
    if (e["method"] != "Network.requestWillBeSent") continue;
    const std::string u = e["params"]["request"]["url"];
    ++requests;
    EXPECT_TRUE(u.rfind(url, 0) == 0 || u.rfind("data:", 0) == 0 || u.rfind("about:", 0) == 0) << "request outside localhost: " << u;
    if (u.find("/three/three.min.js") != std::string::npos) got_three = true;
    if (u.find("/frames.json") != std::string::npos) got_frames = true;
  }
  if (network_log) EXPECT_TRUE(got_three && got_frames) << requests << " requests logged";
  if (std::getenv("MOMAV_MONITOR_DEBUG"))
    for (const auto& e : cdp.events)
      if (e["method"] == "Network.responseReceived" || e["method"] == "Network.requestWillBeSent")
        std::printf("%s %s %s\n", e["method"].get<std::string>().c_str(), e["params"].value("timestamp", json()).dump().c_str(),
                    e["params"].contains("response") ? e["params"]["response"].value("timing", json()).dump().c_str() : "");
  std::printf("browser test: %d requests, all on %s; %.1f s\n", requests, url.c_str(), seconds);
  fs::remove_all(dir);
}
