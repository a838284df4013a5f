#pragma once
// A fixed-rate loop's clock: sleeps to absolute CLOCK_MONOTONIC deadlines (no drift), and counts the cycles that
// overran their period instead of sleeping into the next one.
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
    if (now.tv_sec > next_.tv_sec || (now.tv_sec == next_.tv_sec && now.tv_nsec > next_.tv_nsec)) {
      ++overruns_;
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
