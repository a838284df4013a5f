#pragma once
// Real-time scheduling for the services' threads. Fast DDS 2.9 has no thread settings of its own, so a service
// sets its periodic loop to SCHED_FIFO (use_realtime_scheduling) and, once everything is made, lifts the rest of
// its threads above ordinary processes (raise_threads_except). Both work where the process may (root,
// CAP_SYS_NICE, or an rtprio limit; the systemd units grant it), else nothing changes.
#include <dirent.h>
#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace mf::realtime {

// MAGFLOOR_REALTIME=off in the environment leaves every thread to the normal scheduler (a test that runs many
// services against an observer of its own that is not real-time, or a host where real-time threads are unwelcome).
inline bool realtime_allowed() {
  const char* env = std::getenv("MAGFLOOR_REALTIME");
  return !(env && std::string(env) == "off");
}

// The calling thread to SCHED_FIFO `priority`. Memory is not locked here: with a dozen services on one host,
// mlockall of every process's DDS shared-memory mappings costs seconds at start-up; a rack PC locks memory
// through its unit (LimitMEMLOCK) instead. Returns what was obtained, for the log.
inline std::string use_realtime_scheduling(int priority) {
  if (!realtime_allowed()) return "normal scheduling (MAGFLOOR_REALTIME=off)";
  sched_param p{};
  p.sched_priority = priority;
  const bool fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  return fifo ? "SCHED_FIFO " + std::to_string(priority) : "normal scheduling (no real-time permission)";
}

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
// already at a real-time priority at least as high (a loop's own). A service calls it once everything is made:
// first leaving out the threads its DDS participant started with, which lifts the data-sharing listeners that
// carry the 1 kHz samples (one per reader, made with it) and the service's helpers; then for all at a lower
// priority, which lifts discovery and the transports, so that they cannot hold a lock a real-time loop waits
// for (a writer matching a new reader) while ordinary processes run. Returns how many threads were raised.
inline int raise_threads_except(const std::vector<long>& leave, int priority) {
  if (!realtime_allowed()) return 0;
  const long self = syscall(SYS_gettid);
  int raised = 0;
  sched_param p{};
  p.sched_priority = priority;
  for (const long tid : thread_ids()) {
    if (tid == self || std::find(leave.begin(), leave.end(), tid) != leave.end()) continue;
    const int policy = sched_getscheduler(static_cast<pid_t>(tid));
    sched_param current{};
    sched_getparam(static_cast<pid_t>(tid), &current);
    if ((policy == SCHED_FIFO || policy == SCHED_RR) && current.sched_priority >= priority) continue;
    if (sched_setscheduler(static_cast<pid_t>(tid), SCHED_FIFO, &p) == 0) ++raised;
  }
  return raised;
}

}  // namespace mf::realtime
