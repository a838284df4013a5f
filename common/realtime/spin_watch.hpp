#pragma once
// Finds a thread that spins: on its CPU nearly all the time and never blocking, for seconds. The one such thread
// seen here is Fast DDS 2.9's shared-memory listener: a message whose sender's segment is gone before the listener
// first opens it (a participant that left at once: a sim that failed at start) makes pop() throw before the
// message is taken off the port, and the receive loop catches and pops the same message again, for ever ("Error
// receiving data: No such file or directory", 318k log lines in stop 32; fixed upstream in 2.12.1 by
// eProsima/Fast-DDS#3992, "ignore non-existing segment on pop"). Our transport threads run SCHED_FIFO 1 on the
// same CPU, where one that never blocks holds off all the others (FIFO does not share a priority): every service's
// discovery stops on that host. A real transport thread blocks on its socket or port between messages, many times
// a second, however busy.
#include <sys/types.h>

#include <cstdint>
#include <vector>

namespace mf::realtime {

// What the kernel counts for a thread: CPU time (schedstat) and the times it gave up its CPU to wait.
struct ThreadUsage {
  pid_t tid = 0;
  int64_t cpu_ns = 0;
  uint64_t voluntary_switches = 0;
};

// This process's thread `tid` as /proc/self/task has it; false if it is gone.
bool read_thread_usage(pid_t tid, ThreadUsage& out);

class SpinWatch {
 public:
  // A thread on its CPU at least kMinShare of kWindowNs with fewer than kMaxSwitches waits in it spins. The window
  // is short because the spinner runs SCHED_FIFO until it is found: a spin that starts just after a window opened
  // is found when the next one closes, and two windows plus the command thread's tenth of a second must stay below
  // the kernel's real-time runtime (sched_rt_runtime_us, 950 ms a second), or the kernel throttles every real-time
  // thread on that CPU first (2 s windows: 2.7 s of spin, throttled twice, stop 40). A real transport thread, even
  // a busy one, waits for its socket or port many times in a quarter of a second.
  static constexpr int64_t kWindowNs = 250'000'000;
  static constexpr double kMinShare = 0.8;
  static constexpr uint64_t kMaxSwitches = 5;

  struct Spinning {
    pid_t tid = 0;
    double share = 0;          // of one CPU over the window
    uint64_t switches = 0;     // voluntary waits in the window
  };

  // Whether a window has closed: the time to read the threads' usage and call update().
  bool due(int64_t now_ns) const { return window_start_ns_ < 0 || now_ns - window_start_ns_ >= kWindowNs; }
  // With the watched threads' usage now; returns the threads found spinning over the window that just closed
  // (each once: a thread is reported again only after it blocked in a later window). Empty until a window closed.
  std::vector<Spinning> update(int64_t now_ns, const std::vector<ThreadUsage>& threads);

 private:
  struct Seen {
    ThreadUsage at_start;
    bool reported = false;
  };
  int64_t window_start_ns_ = -1;
  std::vector<Seen> seen_;
};

}  // namespace mf::realtime
