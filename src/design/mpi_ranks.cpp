// Ranks of a design search: MPI when built with it and run under mpirun.
#include "design/mpi_ranks.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <fmt/format.h>
#include <mutex>
#include <thread>

#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/worker_threads.hpp"

#ifdef MOMAV_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace momav::design {
namespace {

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : 0;
}
// Size of the mpirun job this process belongs to (0: not under mpirun).
int launcher_size() {
  for (const char* n : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (int s = env_int(n); s > 0) return s;
  return 0;
}

#ifdef MOMAV_HAVE_MPI
// Waits for a non-blocking collective without spinning: Open MPI's blocking
// collectives busy-poll, so a rank that finished its share early would burn a
// core the other ranks (or other users) need. Polls every 0.2 ms instead.
// The first 50 us spin (a partner a moment behind, as in the per-candidate
// sums of a cooperative search), then 0.1 ms sleeps.
void wait_yielding(MPI_Request& req) {
  int done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(50)) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
  }
  for (;;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

// The work counter of dynamic_for: one 64-bit integer in rank 0's window,
// every rank in a passive-target access epoch (MPI_Win_lock_all) from
// initialization to finalization.
MPI_Win g_counter_win = MPI_WIN_NULL;
std::mutex g_counter_mutex;  // one MPI call at a time (MPI_THREAD_SERIALIZED)

long long counter_fetch_add(long long add) {
  std::lock_guard<std::mutex> lock(g_counter_mutex);
  long long old = 0;
  MPI_Fetch_and_op(&add, &old, MPI_LONG_LONG, 0, 0, MPI_SUM, g_counter_win);
  MPI_Win_flush(0, g_counter_win);
  return old;
}

void finalize_mpi() {
  int fin = 0;
  MPI_Finalized(&fin);
  if (fin) return;
  MPI_Request req;  // ranks that are done wait here for rank 0 (files, figures) without spinning
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  wait_yielding(req);
  if (g_counter_win != MPI_WIN_NULL) {
    MPI_Win_unlock_all(g_counter_win);
    MPI_Win_free(&g_counter_win);
  }
  MPI_Finalize();
}
#endif

}  // namespace

bool mpi_available() {
#ifdef MOMAV_HAVE_MPI
  return true;
#else
  return false;
#endif
}

std::string mpi_description() {
#ifdef MOMAV_HAVE_MPI
  char v[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(v, &len);
  std::string s(v, std::size_t(len));
  if (auto p = s.find_first_of(",\n"); p != std::string::npos) s.resize(p);
  return s;
#else
  return "unavailable (built without MPI)";
#endif
}

Ranks& Ranks::world(bool require_mpi) {
  static Ranks r;
  static std::once_flag once;
  const int job = launcher_size();
  if (!mpi_available() && (require_mpi || job > 1))
    throw InputError("", "Ranks.require_mpi",
                     job > 1 ? fmt::format("this momav was built without MPI, but runs as one of {} mpirun ranks", job)
                             : std::string("MPI unavailable: this momav was built without MPI (libopenmpi-dev)"));
  std::call_once(once, [&] {
#ifdef MOMAV_HAVE_MPI
    if (job > 0 || require_mpi) {
      int init = 0;
      MPI_Initialized(&init);
      int provided = MPI_THREAD_SINGLE;
      if (!init) {
        // SERIALIZED: the worker threads of dynamic_for fetch work (one at a time).
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
        std::atexit(finalize_mpi);
      } else {
        MPI_Query_thread(&provided);
      }
      MPI_Comm_size(MPI_COMM_WORLD, &r.size_);
      MPI_Comm_rank(MPI_COMM_WORLD, &r.rank_);
      r.mpi_ = true;
      // Every rank takes the same decision (provided may differ: the smallest counts).
      int ok = provided >= MPI_THREAD_SERIALIZED ? 1 : 0, all_ok = 0;
      MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
      if (r.size_ > 1 && all_ok && !init) {
        long long* base = nullptr;
        const MPI_Aint bytes = r.rank_ == 0 ? MPI_Aint(sizeof(long long)) : 0;
        if (MPI_Win_allocate(bytes, int(sizeof(long long)), MPI_INFO_NULL, MPI_COMM_WORLD, &base, &g_counter_win) ==
            MPI_SUCCESS) {
          MPI_Win_lock_all(MPI_MODE_NOCHECK, g_counter_win);
          if (r.rank_ == 0) {
            const long long zero = 0;
            MPI_Put(&zero, 1, MPI_LONG_LONG, 0, 0, 1, MPI_LONG_LONG, g_counter_win);
            MPI_Win_flush(0, g_counter_win);
          }
          MPI_Barrier(MPI_COMM_WORLD);
          r.counter_ = true;
        }
      }
      MPI_Comm local;
      MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local);
      MPI_Comm_size(local, &r.local_size_);
      MPI_Comm_free(&local);
    }
#endif
  });
  return r;
}

void Ranks::sum(std::vector<double>& values) const {
#ifdef MOMAV_HAVE_MPI
  if (mpi_ && size_ > 1 && !values.empty()) {
    const auto t0 = std::chrono::steady_clock::now();
    MPI_Request req;
    MPI_Iallreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD, &req);
    wait_yielding(req);
    wait_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
#else
  (void)values;
#endif
}

void Ranks::barrier() const {
#ifdef MOMAV_HAVE_MPI
  if (mpi_ && size_ > 1) {
    const auto t0 = std::chrono::steady_clock::now();
    MPI_Request req;
    MPI_Ibarrier(MPI_COMM_WORLD, &req);
    wait_yielding(req);
    wait_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
#endif
}

int Ranks::default_threads() const {
  const int hw = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, hw / std::max(1, local_size_));
}

void Ranks::dynamic_for(int n, int threads, int chunk, const std::function<void(int)>& f) const {
  if (n <= 0) return;
  chunk = std::max(1, chunk);
  const int chunks = (n + chunk - 1) / chunk;
  auto run_chunk = [&](int c) {
    for (int i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) f(i);
  };
  if (size_ == 1) {
    parallel_for(chunks, threads, run_chunk);
    return;
  }
  if (!counter_) {
    std::vector<int> mine;
    for (int c = rank_; c < chunks; c += size_) mine.push_back(c);
    parallel_for(int(mine.size()), threads, [&](int j) { run_chunk(mine[j]); });
    return;
  }
#ifdef MOMAV_HAVE_MPI
  // Chunk c = counter - base. Each rank stops at its first fetch past the
  // end (later threads see `exhausted`), so the counter ends at exactly
  // base + chunks + size: the next call's base, known to every rank.
  const long long base = counter_base_;
  counter_base_ += chunks + size_;
  std::mutex m;
  bool exhausted = false;
  auto next = [&]() -> int {
    std::lock_guard<std::mutex> lock(m);
    if (exhausted) return -1;
    const long long c = counter_fetch_add(1) - base;
    if (c >= chunks) {
      exhausted = true;
      return -1;
    }
    return int(c);
  };
  std::exception_ptr error;
  auto worker = [&] {
    try {
      for (int c = next(); c >= 0; c = next()) {
        io::throw_if_interrupted();
        run_chunk(c);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      if (!error) error = std::current_exception();
      exhausted = true;
    }
  };
  threads = std::clamp(threads, 1, chunks);
  io::run_workers(threads, worker);
  if (error) std::rethrow_exception(error);
#else
  (void)threads;
#endif
}

void parallel_for(int n, int threads, const std::function<void(int)>& f) {
  if (n <= 0) return;
  threads = std::clamp(threads, 1, n);
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex m;
  auto worker = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n) return;
      try {
        io::throw_if_interrupted();
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        next = n;
        return;
      }
    }
  };
  io::run_workers(threads, worker);
  if (error) std::rethrow_exception(error);
}

}  // namespace momav::design
