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
void wait_yielding(MPI_Request& req) {
  int done = 0;
  for (;;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void finalize_mpi() {
  int fin = 0;
  MPI_Finalized(&fin);
  if (fin) return;
  MPI_Request req;  // ranks that are done wait here for rank 0 (files, figures) without spinning
  MPI_Ibarrier(MPI_COMM_WORLD, &req);
  wait_yielding(req);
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
    throw InputError("", "--mpi",
                     job > 1 ? fmt::format("this momav was built without MPI, but runs as one of {} mpirun ranks", job)
                             : std::string("MPI unavailable: this momav was built without MPI (libopenmpi-dev)"));
  std::call_once(once, [&] {
#ifdef MOMAV_HAVE_MPI
    if (job > 0 || require_mpi) {
      int init = 0;
      MPI_Initialized(&init);
      if (!init) {
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        std::atexit(finalize_mpi);
      }
      MPI_Comm_size(MPI_COMM_WORLD, &r.size_);
      MPI_Comm_rank(MPI_COMM_WORLD, &r.rank_);
      r.mpi_ = true;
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
    MPI_Request req;
    MPI_Iallreduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD, &req);
    wait_yielding(req);
  }
#else
  (void)values;
#endif
}

void Ranks::barrier() const {
#ifdef MOMAV_HAVE_MPI
  if (mpi_ && size_ > 1) {
    MPI_Request req;
    MPI_Ibarrier(MPI_COMM_WORLD, &req);
    wait_yielding(req);
  }
#endif
}

int Ranks::default_threads() const {
  const int hw = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, hw / std::max(1, local_size_));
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
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace momav::design
