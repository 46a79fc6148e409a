#pragma once
// Progress of long sweeps on stderr: "label: 42% (1234/32761)", rewritten in
// place at most ~5 times a second; silent when disabled (--quiet) .
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace momav::io {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled = true);
  ~Progress();
  // Thread-safe; cheap when called often.
  void advance(std::size_t n = 1);
  void finish();
  static void set_globally_enabled(bool enabled);

 private:
  void print(std::size_t done);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::atomic<long long> last_print_ns_{0};
  std::mutex mutex_;
  bool finished_ = false;
};

}  // namespace momav::io
