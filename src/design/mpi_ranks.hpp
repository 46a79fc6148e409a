#pragma once
// The processes of one design search or sweep: one (threads only) or the
// ranks of `mpirun -np K` (Open MPI, optional at build time). Work items are
// split by index (item i on rank i % K) and gathered with a sum over ranks,
// so results are the same whatever the number of ranks. Only rank 0 prints
// and writes files.
#include <functional>
#include <string>
#include <vector>

namespace momav::design {

class Ranks {
 public:
  // The process group. Under mpirun (or with require_mpi) MPI is initialized
  // on first use and finalized at exit. Throws InputError("--mpi") when MPI is
  // required, or the process runs under an mpirun of several ranks, but this
  // build has no MPI.
  static Ranks& world(bool require_mpi = false);
  int size() const { return size_; }
  int rank() const { return rank_; }
  bool root() const { return rank_ == 0; }
  bool uses_mpi() const { return mpi_; }
  // Ranks on this node (for the default thread count).
  int local_size() const { return local_size_; }
  // Element-wise sum over ranks; every rank gets the result.
  void sum(std::vector<double>& values) const;
  void barrier() const;
  // Wall seconds this process has spent waiting in sum() and barrier() (for
  // the timing counters: work = wall - waits).
  double wait_s() const { return wait_s_; }
  // Default worker threads of one rank: the cores shared by the local ranks.
  int default_threads() const;
  // Runs f(i) once for every i in [0, n), on some thread of some rank:
  // chunks of `chunk` items are handed out in index order from a counter on
  // rank 0 (MPI one-sided fetch-and-add, no waiting for the other ranks), so
  // a faster or less loaded rank takes more of them. Every rank must make the
  // same dynamic_for calls in the same order (as for a collective; n equal);
  // f stores its results by index, a sum() gathers them, so which rank ran
  // which item does not change the result. One process: dynamic over the
  // threads. Without the counter (MPI without one-sided support, or only
  // MPI_THREAD_FUNNELED): chunk c on rank c % size.
  void dynamic_for(int n, int threads, int chunk, const std::function<void(int)>& f) const;
  bool has_shared_counter() const { return counter_; }

 private:
  Ranks() = default;
  int size_ = 1, rank_ = 0, local_size_ = 1;
  bool mpi_ = false;
  bool counter_ = false;           // the one-sided work counter on rank 0 exists
  mutable long long counter_base_ = 0;  // its value where the current dynamic_for starts
  mutable double wait_s_ = 0;
};

// True when this build has MPI.
bool mpi_available();
// "Open MPI v4.1.4 ..." or "unavailable (built without MPI)".
std::string mpi_description();

// Runs f(i) for i in [0, n) on `threads` workers (dynamic, by index); the
// results the caller stores by index do not depend on the thread count.
// Rethrows the first exception (e.g. Interrupted) after all workers stopped.
void parallel_for(int n, int threads, const std::function<void(int)>& f);

}  // namespace momav::design
