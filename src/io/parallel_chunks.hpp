#pragma once
// The worker pool of the orientation sweeps: body(begin, end) runs over
// [0, n) in chunks handed out to `threads` workers (0 = all cores, fewer for
// small n); progress advances per chunk; a SIGINT stops the workers at the
// next chunk (the body may poll io::interrupted() more often) and then
// momav::Interrupted is thrown, so no caller writes a partial result.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include "io/interrupt.hpp"
#include "io/progress.hpp"
#include "io/worker_threads.hpp"

namespace momav::io {

template <class Body>
void parallel_chunks(std::size_t n, int threads, std::size_t chunk, Progress& progress, Body&& body) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = int(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / 256)));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (;;) {
      if (interrupted()) return;
      const std::size_t begin = next.fetch_add(chunk);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + chunk);
      body(begin, end);
      progress.advance(end - begin);
    }
  };
  run_workers(threads, worker);
  throw_if_interrupted();
  progress.finish();
}

}  // namespace momav::io
