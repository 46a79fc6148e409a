#include "simulation/flight_queue.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>

#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"
#include "io/worker_threads.hpp"

namespace momav::simulation {

FlightQueueResult run_flight_queue(std::size_t n, int jobs, const std::string& label,
                                   const std::function<void(std::size_t)>& run_job) {
  FlightQueueResult r;
  r.done.assign(n, 0);
  std::atomic<std::size_t> next{0}, finished{0};
  std::mutex err_mutex;
  std::string error;
  io::Progress progress(label, n);
  auto worker = [&] {
    for (;;) {
      if (io::interrupted()) return;
      const std::size_t j = next.fetch_add(1);
      if (j >= n) return;
      try {
        run_job(j);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(err_mutex);
        if (error.empty()) error = e.what();
        next = n;
        return;
      }
      if (io::interrupted()) return;
      r.done[j] = 1;
      finished.fetch_add(1);
      progress.advance();
    }
  };
  io::run_workers(std::max(1, std::min<int>(jobs, int(n))), worker);
  if (!error.empty()) throw InputError(error);
  r.finished = finished.load();
  r.interrupted = io::interrupted();
  if (!r.interrupted) progress.finish();
  return r;
}

}  // namespace momav::simulation
