#pragma once
// A witness for the host itself: a thread that sleeps 1 ms at a time (clock_nanosleep to an absolute time) on a CPU
// that carries no loop (the first, if every one does), at a SCHED_FIFO priority above the loops', and keeps how
// late it woke. Nothing of MagFloor can delay it there, so when it wakes 24 ms late at the same instant as the
// loops, the host stopped (a virtual machine's vCPUs paused, a kernel stall), not the stack. magfloor-soak runs one
// beside the installation it holds.
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace mf::realtime {

struct HostStall {
  int64_t at_ns = 0;    // CLOCK_REALTIME of the late wake-up
  int64_t late_ns = 0;  // how late it woke
};

struct HostStallSnapshot {
  uint64_t wakeups = 0;
  int64_t max_late_ns = 0;
  int64_t max_late_at_ns = 0;   // CLOCK_REALTIME of that wake-up; 0: none yet
  uint64_t late_over_5ms = 0;   // wake-ups 5 ms or more late
  std::string placement;        // "SCHED_FIFO 90 on CPU 0, beside no loop", or why it got less
  std::vector<HostStall> stalls;  // the wake-ups keep_from_ns or more late, oldest first (the last kKeptStalls)
};

// Where a witness runs and what it keeps. The default: the host's witness, beside the loops. On a loops' core at
// SCHED_FIFO 99 (above the loops and everything of the stack), it is late only when the core was held from every
// thread of the guest: by the host (a vCPU held), an interrupt, or a kernel section that cannot be preempted.
struct HostStallProbeOptions {
  int cpu = -1;                        // -1: the first CPU that carries no loop
  int priority = 90;                   // above kHighestLoopPriority: nothing of the stack preempts it
  int64_t keep_from_ns = 5'000'000;    // the wake-ups at least this late are kept as stalls
};

class HostStallProbe {
 public:
  static constexpr int kKeptStalls = 4096;  // a loops' core's witness keeps ~500 an hour (0.5 ms and up)
  explicit HostStallProbe(const HostStallProbeOptions& options = {});  // starts the thread
  ~HostStallProbe();
  HostStallProbe(const HostStallProbe&) = delete;
  HostStallProbe& operator=(const HostStallProbe&) = delete;
  HostStallSnapshot snapshot() const;

 private:
  void run();
  void keep(int64_t at_ns, int64_t late_ns);
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> wakeups_{0}, late_over_5ms_{0};
  std::atomic<int64_t> max_late_ns_{0}, max_late_at_ns_{0};
  // The witness only tries the lock (a snapshot holds it for a copy): a stall it could not keep is still counted.
  mutable std::mutex stalls_mutex_;
  std::array<HostStall, kKeptStalls> stalls_{};
  uint64_t stalls_kept_ = 0;
  HostStallProbeOptions options_;
  std::string placement_;
  std::atomic<bool> placed_{false};
  std::thread thread_;
};

}  // namespace mf::realtime
