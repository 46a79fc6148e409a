#pragma once
// One process-wide lock for every Ipopt call. Ipopt 3.11 with Debian's
// sequential MUMPS keeps global solver state: two solves at once crash
// (bench/ipopt_thread_probe.cpp). Every TNLP solve takes this lock.
#include <mutex>

namespace momav {
std::mutex& ipopt_mutex();
}  // namespace momav
