#pragma once
// Writes a flight log to its CSV file while the drone flies, so a process
// that is killed (SIGKILL, a crash, the battery pulled) leaves a readable
// log up to its last flush, and the events beside it.
//
// Why a writer thread and not a write from the loop: a write(2) to a file
// can block for as long as the disk takes (an SD card under write-back,
// a full page cache), and O_NONBLOCK has no effect on regular files. So the
// loop only appends rows to the log's fixed-capacity row buffer (reserved
// before the flight; FlightLog::append never allocates) and publishes the
// count with a release store; this thread, started before the loop, wakes
// every kFlushPeriodS (0.1 s, five times the required 0.5 s) or when the
// loop signals an event (a non-blocking eventfd write), formats the new
// rows into its own preallocated buffer (no allocation) and writes them.
// On an event it also writes the event lines and fdatasync()s both files.
// The loop never waits for this thread; a slow disk only delays the file.
//
// The thread sets itself to the normal policy (SCHED_OTHER) on any CPU, also
// when it was created by a loop thread already at SCHED_FIFO or pinned
// (`momav fly --realtime --cpu N`), so it never competes with the loop.
//
// Files: the CSV at `path` (header written before the flight, then whole
// rows) and the event lines at flight_log_events_path(path), one
// "t=12.345 s: text" per line. Rows are only ever written whole, but a
// reader must still accept a file cut inside a row (a full disk, a copy
// of a file being written): flight_log_reader and `momav plot` drop such a
// partial last row and say so once.
#include <atomic>
#include <cstddef>
#include <string>
#include <thread>
#include <vector>

namespace momav::flight {

class FlightLog;
struct FlightLogRow;

// "<dir>/<stem>.events.txt" beside "<dir>/<stem>.csv".
std::string flight_log_events_path(const std::string& csv_path);

// The CSV header line for `arms` arms (with its '\n'; columns in docs/flight.md).
std::string flight_log_csv_header(int arms);
// One CSV row (with its '\n') into out[0, capacity); returns its length, or 0
// when it does not fit (kMaxRowChars always does). Never allocates.
std::size_t format_flight_log_row(const FlightLogRow& r, int arms, char* out, std::size_t capacity);
inline constexpr std::size_t kFlightLogMaxRowChars = 4096;

class FlightLogWriter {
 public:
  static constexpr double kFlushPeriodS = 0.1;

  // Opens (truncates) both files and writes the header; throws InputError
  // naming the path when it cannot. The log must be reserved (its row buffer
  // never reallocates) and its arm count set; it must outlive the writer.
  FlightLogWriter(const std::string& path, const FlightLog& log);
  ~FlightLogWriter();
  FlightLogWriter(const FlightLogWriter&) = delete;
  FlightLogWriter& operator=(const FlightLogWriter&) = delete;

  // From the loop: wake the writer now (an event). Non-blocking, no allocation.
  void wake();
  // Writes everything published, syncs and closes both files, stops the thread.
  // Returns "" or the first write error (e.g. "No space left on device"). Idempotent.
  std::string close();

  const std::string& path() const { return path_; }
  long rows_written() const { return rows_written_.load(std::memory_order_relaxed); }

 private:
  void run();
  void drain(bool sync);
  void put(int fd, const char* data, std::size_t n);

  const FlightLog& log_;
  std::string path_, events_path_;
  int fd_ = -1, events_fd_ = -1, wake_fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<long> rows_written_{0};
  long events_written_ = 0;
  std::vector<char> buf_;  // sized once in the constructor
  std::size_t used_ = 0;
  int error_ = 0;  // first errno of a failed write
  bool closed_ = false;
  std::thread thread_;
};

}  // namespace momav::flight
