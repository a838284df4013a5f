#pragma once
// A fixed-rate loop's clock: sleeps to absolute CLOCK_MONOTONIC deadlines (no drift), and counts the cycles that
// overran their period instead of sleeping into the next one; after a stall of more than a period it re-anchors.
#include <time.h>

#include <cstdint>

namespace mf::realtime {

class PeriodicTimer {
 public:
  explicit PeriodicTimer(int64_t period_ns) : period_ns_(period_ns) { clock_gettime(CLOCK_MONOTONIC, &next_); }

  // Sleeps until the end of the current period; returns false (without sleeping) if it has already passed.
  bool wait_next() {
    next_.tv_nsec += period_ns_;
    while (next_.tv_nsec >= 1'000'000'000) {
      next_.tv_nsec -= 1'000'000'000;
      ++next_.tv_sec;
    }
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t late_ns = (now.tv_sec - next_.tv_sec) * 1'000'000'000 + (now.tv_nsec - next_.tv_nsec);
    if (late_ns > 0) {
      ++overruns_;
      // More than a period behind (the host stalled): the lost cycles are skipped, not run back to back, so that
      // counters of cycles (a deadline, a stale pose) do not race through them.
      if (late_ns > period_ns_) next_ = now;
      return false;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr);
    return true;
  }
  uint64_t overruns() const { return overruns_; }

 private:
  int64_t period_ns_;
  timespec next_{};
  uint64_t overruns_ = 0;
};

}  // namespace mf::realtime
