#include "flight/onboard_flight.hpp"

#include "flight/tick_pacer.hpp"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cctype>
#include <cstring>
#include <thread>

namespace momav::flight {
namespace {
double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

OnboardFlight::OnboardFlight(const OnboardFlightOptions& o, const SetpointSource& sp) : o_(o) {
  const FlyableAirframe af = load_flyable_airframe(o.airframe_path);
  hw_ = hw::load_hardware_config(o.hardware_path);
  check_arm_slots(af.airframe, af.path, hw_);
  pose_ = make_pose_source(o.pose);
  bus_ = std::make_unique<hw::LinuxI2cBus>(o.bus);
  link_ = std::make_unique<hw::MomavLink>(*bus_, hw_);
  VehicleStackOptions so = o.stack;
  so.remote = nullptr;
  so.radio = nullptr;
  if (!o.remote_device.empty()) {
    radio_ = std::make_unique<SerialRadio>(o.remote_device, o_.remote);
    if (!o.remote_log.empty()) radio_->record_to(o.remote_log);
    so.remote = &o_.remote;
    so.radio = radio_.get();
  }
  stack_ = std::make_unique<VehicleStack>(af, hw_, *link_, *pose_, sp, log_, so);
  log_.reserve(std::size_t((o.time_limit_s + kOnboardLandingBudgetS) * so.loop.rate_hz) + 16);
}

OnboardFlight::~OnboardFlight() = default;

double OnboardFlight::elapsed_s() const { return steady_s() - t0_; }

StdinCommand parse_stdin_command(const char* line, std::size_t n) {
  std::size_t b = 0, e = n;
  while (b < e && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(line[e - 1]))) --e;
  auto is = [&](const char* word) {
    const std::size_t len = std::strlen(word);
    if (e - b != len) return false;
    for (std::size_t k = 0; k < len; ++k)
      if (std::tolower(static_cast<unsigned char>(line[b + k])) != word[k]) return false;
    return true;
  };
  if (is("arm")) return StdinCommand::Arm;
  if (is("disarm")) return StdinCommand::Disarm;
  if (is("land")) return StdinCommand::Land;
  return e > b ? StdinCommand::Unknown : StdinCommand::None;
}

// Reads whole lines from stdin without blocking; each is one command.
void OnboardFlight::poll_stdin() {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (stdin_closed_ || ::poll(&p, 1, 0) <= 0 || !(p.revents & (POLLIN | POLLHUP))) return;
  char buf[256];
  const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
  if (n <= 0) {
    stdin_closed_ = true;  // end of input: no more commands (the flight goes on)
    return;
  }
  for (ssize_t k = 0; k < n; ++k) {
    if (buf[k] != '\n') {
      if (line_len_ < sizeof line_) line_[line_len_] = buf[k];
      ++line_len_;
      continue;
    }
    const StdinCommand c =
        line_len_ <= sizeof line_ ? parse_stdin_command(line_, line_len_) : StdinCommand::Unknown;
    line_len_ = 0;
    if (c == StdinCommand::Arm) loop().request_arm();
    else if (c == StdinCommand::Disarm) loop().request_disarm();
    else if (c == StdinCommand::Land) loop().request_landing("operator typed land");
    else if (c == StdinCommand::Unknown) log_.event(elapsed_s(), "stdin: unknown command (expected arm, disarm or land)");
  }
}

bool OnboardFlight::run() {
  FlightLoop& loop = stack_->loop();
  t0_ = steady_s();
  if (!loop.start(elapsed_s())) {
    loop.shutdown();
    return false;
  }
  if (radio_)
    std::fprintf(stderr, "momav fly: arm with the transmitter's arm switch (sticks nominal); Ctrl-C stops (throttle 0)\n");
  else
    std::fprintf(stderr, "momav fly: type 'arm' or 'disarm' and Enter; Ctrl-C stops (throttle 0)\n");
  TickPacer pacer(o_.stack.loop.rate_hz, std::chrono::steady_clock::now());
  // At the time limit a flight in the air lands; it has kOnboardLandingBudgetS to touch down.
  bool landing_requested = false;
  for (;;) {
    if (elapsed_s() >= o_.time_limit_s && !landing_requested) {
      landing_requested = true;
      loop.request_landing("time limit reached");
    }
    if (elapsed_s() >= o_.time_limit_s + (landing_requested ? kOnboardLandingBudgetS : 0.0)) break;
    if (!radio_) poll_stdin();
    const double t = elapsed_s();
    if (!loop.tick(t) || loop.fault() == Fault::Signal) break;
    // A tick that ends after the next tick's deadline is an overrun, counted in the log.
    double late_s = 0;
    const auto next = pacer.next(std::chrono::steady_clock::now(), late_s);
    if (late_s > 0) log_.note_overrun(t, late_s);
    std::this_thread::sleep_until(next);
  }
  loop.shutdown();
  if (radio_ && !o_.remote_log.empty())
    std::fprintf(stderr, "momav fly: %ld receiver bytes recorded to %s\n", radio_->finish_recording(), o_.remote_log.c_str());
  return true;
}

}  // namespace momav::flight
