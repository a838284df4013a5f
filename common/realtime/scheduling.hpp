#pragma once
// Real-time scheduling for a service's periodic thread: SCHED_FIFO at the given priority where the process may
// (root, CAP_SYS_NICE, or an rtprio limit; the systemd units grant it), else the normal scheduler. Memory is
// locked as well where permitted so a page fault cannot stall the loop. Returns what was obtained, for the log.
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <string>

namespace mf::realtime {

inline std::string use_realtime_scheduling(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  const bool fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  return std::string(fifo ? "SCHED_FIFO " + std::to_string(priority) : "normal scheduling (no real-time permission)") +
         (locked ? ", memory locked" : "");
}

}  // namespace mf::realtime

#include <dirent.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace mf::realtime {

// The ids of the process's threads as they are now.
inline std::vector<long> thread_ids() {
  std::vector<long> ids;
  if (DIR* dir = opendir("/proc/self/task")) {
    while (dirent* e = readdir(dir))
      if (const long tid = std::strtol(e->d_name, nullptr, 10); tid > 0) ids.push_back(tid);
    closedir(dir);
  }
  return ids;
}

// Raises to SCHED_FIFO `priority` every thread of the process that is not the caller, not in `leave` and not
// already at a real-time priority at least as high. A service calls it once everything is made, leaving out the
// threads its DDS participant started with (discovery, the transports' receive threads): what remains are the
// data-sharing listeners that carry the 1 kHz samples (one per reader, made with it) and the service's helpers.
// Discovery then cannot hold the 1 kHz samples back on a busy host: Fast DDS 2.9 has no thread settings of its own.
// Returns how many threads were raised.
inline int raise_threads_except(const std::vector<long>& leave, int priority) {
  const long self = syscall(SYS_gettid);
  int raised = 0;
  sched_param p{};
  p.sched_priority = priority;
  for (const long tid : thread_ids()) {
    if (tid == self || std::find(leave.begin(), leave.end(), tid) != leave.end()) continue;
    const int policy = sched_getscheduler(static_cast<pid_t>(tid));
    sched_param current{};
    sched_getparam(static_cast<pid_t>(tid), &current);
    if ((policy == SCHED_FIFO || policy == SCHED_RR) && current.sched_priority >= priority) continue;  // a loop's own
    if (sched_setscheduler(static_cast<pid_t>(tid), SCHED_FIFO, &p) == 0) ++raised;
  }
  return raised;
}

}  // namespace mf::realtime
