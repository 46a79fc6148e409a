#pragma once
// The flight loop's thread on a real computer (`momav fly --realtime[=PRIO] [--cpu N]`):
// SCHED_FIFO at a fixed priority, so no ordinary process on the machine can
// preempt a tick; all memory locked (mlockall of the current and future
// pages), so no tick waits for a page to be faulted in from disk; and
// optionally pinned to one CPU. Call it on the loop's thread once the
// flight is set up (the log's row buffer reserved), before anything is
// written. Threads created later inherit the policy and the CPU: the flight
// log's writer thread sets itself back to normal (flight_log_writer.hpp).
//
// Permissions: SCHED_FIFO needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least
// the priority; mlockall needs CAP_IPC_LOCK or an RLIMIT_MEMLOCK above the
// process's size (the flight log's buffer: ~90 B per arm and tick). When
// either is refused, enter_realtime throws InputError: one line naming the
// option, the error and what to do.
#include <string>

namespace momav::flight {

// The default SCHED_FIFO priority: below the kernel's threaded interrupt handlers (50), which the
// I2C transfers of each tick wait for.
inline constexpr int kDefaultRealtimePriority = 40;

struct RealtimeOptions {
  int priority = 0;  // SCHED_FIFO priority 1..99; 0: leave the scheduling as it is
  int cpu = -1;      // pin the thread to this CPU; -1: any
};

// Which step failed and why, as the one line enter_realtime throws (pure, for tests).
enum class RealtimeStep { Affinity, MemoryLock, Scheduler };
std::string realtime_error_message(RealtimeStep step, int err, const RealtimeOptions& o);

// Pin (when cpu >= 0), lock memory and switch to SCHED_FIFO (when priority > 0). Throws
// InputError (option --realtime or --cpu) when a step is refused; nothing is changed by the
// steps after the one that failed.
void enter_realtime(const RealtimeOptions& o);

// The calling thread's policy and priority now, e.g. "SCHED_FIFO 50" or "SCHED_OTHER".
std::string current_scheduling();

}  // namespace momav::flight
