#pragma once
// Runs worker() on `threads` threads at once (in the calling thread when
// threads <= 1) and returns when all have returned. The workers share their
// work themselves (an atomic counter, io/parallel_chunks.hpp and the others);
// a worker must not throw (catch and hand the exception over instead).
#include <thread>
#include <vector>

namespace momav::io {

template <class Worker>
void run_workers(int threads, Worker&& worker) {
  if (threads <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads));
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace momav::io
