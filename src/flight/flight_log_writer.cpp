#include "flight/flight_log_writer.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>

#include "flight/arming_state.hpp"
#include "flight/flight_log.hpp"
#include "flight/telemetry/telemetry_codec.hpp"
#include "io/errors.hpp"

namespace momav::flight {

std::string flight_log_events_path(const std::string& csv_path) {
  std::filesystem::path p(csv_path);
  return (p.parent_path() / (p.stem().string() + ".events.txt")).string();
}

std::string flight_log_csv_header(int n) {
  std::string h =
      "t_s,state,x_m,y_m,z_m,qw,qx,qy,qz,sp_x_m,sp_y_m,sp_z_m,sp_qw,sp_qx,sp_qy,sp_qz,"
      "force_x_N,force_y_N,force_z_N,torque_x_Nm,torque_y_Nm,torque_z_Nm";
  for (const char* stem : {"throttle_", "arm_setpoint_rad_", "arm_angle_rad_"})
    for (int i = 0; i < n; ++i) h += fmt::format(",{}{}", stem, i);
  h += ",voltage_V";
  for (const char* stem : {"current_A_", "rpm_"})
    for (int i = 0; i < n; ++i) h += fmt::format(",{}{}", stem, i);
  h += ",position_error_mm,orientation_error_deg,max_axis_vertical,allocator_status,iterations,compute_us,radio_link,"
       "radio_link_quality_pct,tick_overruns\n";
  return h;
}

namespace {

// Formats into a fixed buffer; `ok` turns false when it would overflow.
struct RowOut {
  char* p;
  char* end;
  bool ok = true;
  template <typename... A>
  void put(fmt::format_string<A...> f, A&&... a) {
    if (!ok) return;
    const std::size_t room = std::size_t(end - p);
    const auto r = fmt::format_to_n(p, room, f, std::forward<A>(a)...);
    if (r.size > room) {
      ok = false;
      return;
    }
    p += r.size;
  }
  void num(double x) { put(",{:.6g}", x); }
};

}  // namespace

std::size_t format_flight_log_row(const FlightLogRow& r, int n, char* out, std::size_t capacity) {
  RowOut o{out, out + capacity};
  auto arms = [&](const std::array<float, kFlightLogMaxArms>& a) {
    for (int i = 0; i < n; ++i) o.num(a[std::size_t(i)]);
  };
  o.put("{:.4f},{}", r.t_s, to_string(ArmState(r.state)));
  for (float x : r.position_m) o.num(x);
  for (float x : r.orientation_wxyz) o.num(x);
  for (float x : r.setpoint_position_m) o.num(x);
  for (float x : r.setpoint_orientation_wxyz) o.num(x);
  for (float x : r.force_world_N) o.num(x);
  for (float x : r.torque_world_Nm) o.num(x);
  arms(r.throttle);
  arms(r.arm_setpoint_rad);
  arms(r.arm_angle_rad);
  o.num(r.voltage_V);
  arms(r.current_A);
  arms(r.rpm);
  o.num(r.position_error_mm);
  o.num(r.orientation_error_deg);
  o.num(r.max_axis_vertical);
  o.num(r.allocator_status);
  o.num(r.iterations);
  o.num(r.compute_us);
  o.put(",{},", to_string(TelemetryRadioLink(r.radio_link)));
  if (r.radio_link_quality_pct >= 0) o.put("{}", r.radio_link_quality_pct);  // empty: not reported
  o.put(",{}\n", r.tick_overruns);
  return o.ok ? std::size_t(o.p - out) : 0;
}

namespace {

int open_for_writing(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, "", std::string("cannot write the flight log: ") + std::strerror(errno));
  return fd;
}

}  // namespace

FlightLogWriter::FlightLogWriter(const std::string& path, const FlightLog& log)
    : log_(log), path_(path), events_path_(flight_log_events_path(path)) {
  // Room for one flush period of rows at 2000 Hz and then some; a longer backlog is written in several pieces.
  buf_.resize(256 * 1024);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
  try {
    fd_ = open_for_writing(path_);
    events_fd_ = open_for_writing(events_path_);
  } catch (...) {
    if (fd_ >= 0) ::close(fd_);
    ::close(wake_fd_);
    throw;
  }
  const std::string header = flight_log_csv_header(log.arm_count());
  put(fd_, header.data(), header.size());
  thread_ = std::thread([this] { run(); });
}

FlightLogWriter::~FlightLogWriter() { close(); }

void FlightLogWriter::wake() {
  const std::uint64_t one = 1;
  // Non-blocking; a full counter (never in practice) only means the writer is already due to wake.
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void FlightLogWriter::put(int fd, const char* data, std::size_t n) {
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
      return;
    }
    data += w;
    n -= std::size_t(w);
  }
}

void FlightLogWriter::drain(bool sync) {
  const FlightLogRow* rows = log_.rows().data();
  const std::size_t published = log_.published_rows();
  const int arms = log_.arm_count();
  for (std::size_t k = std::size_t(rows_written_.load(std::memory_order_relaxed)); k < published; ++k) {
    if (buf_.size() - used_ < kFlightLogMaxRowChars) {
      put(fd_, buf_.data(), used_);
      used_ = 0;
    }
    used_ += format_flight_log_row(rows[k], arms, buf_.data() + used_, buf_.size() - used_);
  }
  put(fd_, buf_.data(), used_);
  used_ = 0;
  rows_written_.store(long(published), std::memory_order_relaxed);
  const int events = log_.events();
  for (; events_written_ < events; ++events_written_) {
    const char* text = log_.event_text(int(events_written_));
    put(events_fd_, text, std::strlen(text));
    put(events_fd_, "\n", 1);
  }
  if (sync) {
    ::fdatasync(fd_);
    ::fdatasync(events_fd_);
  }
}

void FlightLogWriter::run() {
  // Whatever the creating thread was (`momav fly --realtime` may already run the loop's thread at
  // SCHED_FIFO, pinned to one CPU): this thread runs at normal priority on any CPU, so it never
  // competes with the loop.
  sched_param normal{};
  ::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &normal);
  cpu_set_t all;
  CPU_ZERO(&all);
  for (long c = 0; c < ::sysconf(_SC_NPROCESSORS_CONF) && c < CPU_SETSIZE; ++c) CPU_SET(int(c), &all);
  ::pthread_setaffinity_np(::pthread_self(), sizeof all, &all);
  const int period_ms = int(kFlushPeriodS * 1000);
  while (!stop_.load(std::memory_order_acquire)) {
    pollfd p{wake_fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, period_ms);
    bool event = false;
    if (r > 0 && (p.revents & POLLIN)) {
      std::uint64_t count = 0;
      event = ::read(wake_fd_, &count, sizeof count) == ssize_t(sizeof count);
    }
    drain(event);
  }
}

std::string FlightLogWriter::close() {
  if (closed_) return error_ ? std::strerror(error_) : "";
  closed_ = true;
  stop_.store(true, std::memory_order_release);
  wake();
  if (thread_.joinable()) thread_.join();
  drain(true);
  ::close(fd_);
  ::close(events_fd_);
  ::close(wake_fd_);
  return error_ ? std::strerror(error_) : "";
}

}  // namespace momav::flight
