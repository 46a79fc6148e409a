#include "flight/realtime_thread.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "io/errors.hpp"

namespace momav::flight {

std::string realtime_error_message(RealtimeStep step, int err, const RealtimeOptions& o) {
  const char* why = std::strerror(err);
  switch (step) {
    case RealtimeStep::Affinity:
      return fmt::format("--cpu: cannot run on CPU {} ({}): give a CPU this process may use (0-{})", o.cpu, why,
                         long(::sysconf(_SC_NPROCESSORS_ONLN)) - 1);
    case RealtimeStep::MemoryLock:
      return fmt::format("--realtime: cannot lock the process's memory (mlockall: {}): run as root, give momav "
                         "CAP_IPC_LOCK (sudo setcap cap_sys_nice,cap_ipc_lock=ep $(command -v momav)) or raise the "
                         "memlock limit (ulimit -l unlimited; /etc/security/limits.conf: USER - memlock unlimited)",
                         why);
    case RealtimeStep::Scheduler:
      return fmt::format("--realtime: SCHED_FIFO priority {} not permitted ({}): run as root, give momav "
                         "CAP_SYS_NICE (sudo setcap cap_sys_nice,cap_ipc_lock=ep $(command -v momav)) or allow "
                         "real-time priorities (ulimit -r {}; /etc/security/limits.conf: USER - rtprio {}); in a "
                         "container also a real-time CPU budget",
                         o.priority, why, o.priority, o.priority);
  }
  return "--realtime: unknown step";
}

void enter_realtime(const RealtimeOptions& o) {
  if (o.priority < 0 || o.priority > 99) throw InputError("", "--realtime", "priority must be 1..99");
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (o.cpu >= CPU_SETSIZE) throw InputError(realtime_error_message(RealtimeStep::Affinity, EINVAL, o));
    CPU_SET(o.cpu, &set);
    const int rc = ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set);
    if (rc != 0) throw InputError(realtime_error_message(RealtimeStep::Affinity, rc, o));
  }
  if (o.priority == 0) return;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    throw InputError(realtime_error_message(RealtimeStep::MemoryLock, errno, o));
  sched_param p{};
  p.sched_priority = o.priority;
  const int rc = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p);
  if (rc != 0) {
    ::munlockall();
    throw InputError(realtime_error_message(RealtimeStep::Scheduler, rc, o));
  }
}

std::string current_scheduling() {
  int policy = 0;
  sched_param p{};
  if (::pthread_getschedparam(::pthread_self(), &policy, &p) != 0) return "unknown";
  switch (policy) {
    case SCHED_FIFO: return fmt::format("SCHED_FIFO {}", p.sched_priority);
    case SCHED_RR: return fmt::format("SCHED_RR {}", p.sched_priority);
    case SCHED_OTHER: return "SCHED_OTHER";
    default: return fmt::format("policy {}", policy);
  }
}

}  // namespace momav::flight
