#pragma once
// What a running process costs, read from /proc: its CPU time to the nanosecond (the scheduler's own run time of
// every thread, /proc/PID/task/TID/schedstat, not the tick-sampled utime), the part of it its real-time threads
// ran, and its resident memory. For the CPU budget benchmark and the soak.
#include <sys/types.h>

#include <cstdint>
#include <optional>

namespace mf::launch {

struct ProcessSample {
  int64_t cpu_ns = 0;           // every thread's run time so far but a SCHED_IDLE keep-awake spinner's (core_keep_awake.hpp)
  int64_t realtime_cpu_ns = 0;  // the SCHED_FIFO / SCHED_RR threads' share of it
  int64_t rss_kb = 0;
  int threads = 0;
};

// Nullopt if the process is gone.
std::optional<ProcessSample> sample_process(pid_t pid);

// CPU percent of one core between two samples `wall_ns` apart.
inline double cpu_percent(int64_t cpu_before_ns, int64_t cpu_after_ns, int64_t wall_ns) {
  return wall_ns > 0 ? 100.0 * static_cast<double>(cpu_after_ns - cpu_before_ns) / static_cast<double>(wall_ns) : 0.0;
}

}  // namespace mf::launch
