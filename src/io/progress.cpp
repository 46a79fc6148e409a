#include "io/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace momav::io {
namespace {
std::atomic<bool> g_enabled{true};
long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

void Progress::set_globally_enabled(bool enabled) { g_enabled = enabled; }

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled && g_enabled.load()) {}

Progress::~Progress() { finish(); }

void Progress::advance(std::size_t n) {
  const std::size_t done = done_.fetch_add(n) + n;
  if (!enabled_) return;
  const long long t = now_ns();
  long long last = last_print_ns_.load(std::memory_order_relaxed);
  if (t - last < 200'000'000LL) return;
  if (!last_print_ns_.compare_exchange_strong(last, t)) return;
  print(done);
}

void Progress::print(std::size_t done) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double pct = total_ ? 100.0 * double(done) / double(total_) : 100.0;
  std::fprintf(stderr, "\r%s: %3.0f%% (%zu/%zu)", label_.c_str(), pct, done, total_);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  print(done_.load());
  std::fprintf(stderr, "\n");
}

}  // namespace momav::io
