#pragma once
// The flight log: one row per control tick, kept in memory (capacity reserved
// before the flight, so the loop never allocates) for the summary, and
// streamed to its CSV file while flying (stream_to: flight_log_writer.hpp,
// flushed every 0.1 s and on every event) or written after the flight
// (write_csv); event lines (arming, faults); tick overruns of a paced loop;
// and the error summary (mean, sigma, P90).
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace momav::flight {

// Per-arm columns have room for 12 arms; the log's arm_count() of them are used.
constexpr int kFlightLogMaxArms = 12;

struct FlightLogRow {
  double t_s = 0;
  std::uint8_t state = 0;  // ArmState
  std::uint8_t allocator_status = 0;
  std::uint8_t iterations = 0;
  std::array<float, 3> position_m{}, setpoint_position_m{};
  std::array<float, 4> orientation_wxyz{}, setpoint_orientation_wxyz{};
  std::array<float, 3> force_world_N{}, torque_world_Nm{};
  std::array<float, kFlightLogMaxArms> throttle{}, arm_setpoint_rad{}, arm_angle_rad{};
  float voltage_V = 0;
  std::array<float, kFlightLogMaxArms> current_A{}, rpm{};
  float position_error_mm = 0, orientation_error_deg = 0;
  float max_axis_vertical = 0;  // max_i |x_i . up|: 1 when an arm axis is vertical (singularity)
  float compute_us = 0;         // time spent in this tick's computation
  std::uint8_t radio_link = 0;  // TelemetryRadioLink (flight/operator/radio_link_state.hpp); 0 = no transmitter
  std::int16_t radio_link_quality_pct = -1;  // receiver's uplink link quality (CRSF); -1 = not reported
  // Ticks so far that ended after the next tick's deadline (a paced loop; set by FlightLog::append).
  std::uint32_t tick_overruns = 0;
};

struct ErrorStats {
  double mean = 0, sigma = 0, p90 = 0, max = 0;
  long samples = 0;
};
ErrorStats error_stats(std::vector<double> values);

struct SingularityPeaks {
  int count = 0;            // instances where an arm axis came within ~11 deg of vertical
  double mean_peak_mm = 0;  // mean of the peak position error around each instance
};

class FlightLogWriter;

class FlightLog {
 public:
  static constexpr int kMaxEvents = 128;
  static constexpr int kEventChars = 200;

  FlightLog();
  ~FlightLog();  // closes a stream (stream_to) that is still open
  FlightLog(const FlightLog&) = delete;
  FlightLog& operator=(const FlightLog&) = delete;

  // Before the flight (and before stream_to): room for this many rows; ignored once streaming.
  void reserve(std::size_t rows);
  // The airframe's arms (1-12): the CSV has this many throttle_i, arm_setpoint_rad_i, ... columns.
  void set_arm_count(int arms) { arm_count_ = arms < 1 ? 1 : arms > kFlightLogMaxArms ? kFlightLogMaxArms : arms; }
  int arm_count() const { return arm_count_; }
  // Appends when capacity is left (never reallocates); returns false when full. The stored
  // row's tick_overruns is the count so far (note_overrun).
  bool append(const FlightLogRow& r);
  void event(double t_s, const char* text);  // stored (first kMaxEvents) and printed via the sink
  const std::vector<FlightLogRow>& rows() const { return rows_; }
  int events() const { return n_events_.load(std::memory_order_acquire); }
  const char* event_text(int k) const { return events_[std::size_t(k)].data(); }
  long dropped_rows() const { return dropped_; }
  // Rows appended so far, for a reader on another thread (the stream writer): rows()[0, n) are complete.
  std::size_t published_rows() const { return published_.load(std::memory_order_acquire); }

  // A paced loop's tick (at t_s) ended `late_s` after the next tick's deadline (onboard_flight,
  // sim_flight); the first one is also an event.
  void note_overrun(double t_s, double late_s);
  long tick_overruns() const { return tick_overruns_; }
  double max_overrun_s() const { return max_overrun_s_; }

  // Streams the log to a CSV file while flying (flight_log_writer.hpp): call after reserve()
  // and set_arm_count(), before the first tick. Throws InputError when the file cannot be opened.
  void stream_to(const std::string& path);
  // Writes the rest, closes the files; "" or the first write error. Idempotent; no-op without a stream.
  std::string close_stream();
  bool streaming() const { return writer_ != nullptr; }

  // Over the rows where the drone was armed (and within the error window, if set).
  ErrorStats position_error() const;
  ErrorStats orientation_error() const;
  // Restricts the error statistics to t in [from, to] (e.g. a trajectory between take-off and landing).
  void set_error_window(double from_s, double to_s) {
    window_from_s_ = from_s;
    window_to_s_ = to_s;
  }
  SingularityPeaks singularity_peaks(double threshold = 0.98, double window_s = 0.5) const;
  // CSV with a header line (docs/flight.md), written atomically.
  void write_csv(const std::string& path) const;

  using Sink = void (*)(const char* line, void* user);
  void set_sink(Sink s, void* user) {
    sink_ = s;
    sink_user_ = user;
  }

 private:
  std::vector<FlightLogRow> rows_;
  std::atomic<std::size_t> published_{0};
  std::array<std::array<char, kEventChars>, kMaxEvents> events_{};
  std::atomic<int> n_events_{0};
  long dropped_ = 0;
  long tick_overruns_ = 0;
  double max_overrun_s_ = 0;
  std::unique_ptr<FlightLogWriter> writer_;
  bool wake_writer_ = false;  // an event came since the last row: the next append wakes the writer
  int arm_count_ = 6;
  double window_from_s_ = -1e300, window_to_s_ = 1e300;
  Sink sink_ = nullptr;
  void* sink_user_ = nullptr;
};

}  // namespace momav::flight
