#pragma once
// The work queue of the flight benchmarks (robustness_bench.hpp,
// safety_bench.hpp): jobs 0..n-1 handed out one at a time to `jobs` worker
// threads, progress on stderr. A SIGINT/SIGTERM stops handing out jobs; a job
// that was running when it arrived is not counted as done (its flight saw the
// signal too). A job's exception stops the queue and is thrown again as
// InputError after the workers have stopped.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace momav::simulation {

struct FlightQueueResult {
  std::vector<char> done;  // per job: finished before any interruption
  std::size_t finished = 0;
  bool interrupted = false;
};

FlightQueueResult run_flight_queue(std::size_t n, int jobs, const std::string& progress_label,
                                   const std::function<void(std::size_t job)>& run_job);

}  // namespace momav::simulation
