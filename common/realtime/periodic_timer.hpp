#pragma once
// A fixed-rate loop's clock: sleeps to absolute CLOCK_MONOTONIC deadlines (no drift), and counts the cycles that
// overran their period instead of sleeping into the next one; after a stall of more than a period it re-anchors.
// Its deadlines lie on the host's grid of whole periods (multiples of the period on CLOCK_MONOTONIC), so that the
// loops of one host wake together: the real-time core then handles one burst of wake-ups instead of idling between
// scattered ones (on this project's VM a wake-up that finds its core idle costs some 40 µs, one that finds it busy
// some 7).
#include <time.h>

#include <cerrno>
#include <cstdint>

namespace mf::realtime {

// The grid the real-time loops of a host wake on: the fieldbus period (2 kHz, §3.2). A loop that is not periodic
// (the plant, due when a sensor frame is) wakes at the grid point after it is due.
inline constexpr int64_t kHostGridNs = 500'000;
inline int64_t next_grid_point(int64_t ns, int64_t grid_ns = kHostGridNs) { return (ns + grid_ns - 1) / grid_ns * grid_ns; }

class PeriodicTimer {
 public:
  explicit PeriodicTimer(int64_t period_ns) : period_ns_(period_ns) { anchor(); }

  // The next deadline becomes the next grid point from now.
  void anchor() {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    const int64_t ns = (now.tv_sec * 1'000'000'000 + now.tv_nsec) / period_ns_ * period_ns_;  // the grid point before
    next_.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
    next_.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  }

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
      lateness_ns_ = late_ns;
      // More than a period behind (the host stalled): the lost cycles are skipped, not run back to back, so that
      // counters of cycles (a deadline, a stale pose) do not race through them.
      if (late_ns > period_ns_) anchor();
      return false;
    }
    // A signal's handler (a thread dump, common/service/thread_dump.hpp) ends the sleep early: it sleeps on.
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_, nullptr) == EINTR) {
    }
    clock_gettime(CLOCK_MONOTONIC, &now);
    lateness_ns_ = (now.tv_sec - next_.tv_sec) * 1'000'000'000 + (now.tv_nsec - next_.tv_nsec);
    return true;
  }
  uint64_t overruns() const { return overruns_; }
  // How late the last wait_next() returned after the period's end (a wake-up's latency, or an overrun).
  int64_t lateness_ns() const { return lateness_ns_; }
  int64_t period_ns() const { return period_ns_; }
  // The deadline the last wait_next() slept to (or found passed), CLOCK_MONOTONIC ns.
  int64_t deadline_ns() const { return static_cast<int64_t>(next_.tv_sec) * 1'000'000'000 + next_.tv_nsec; }

 private:
  int64_t period_ns_;
  timespec next_{};
  uint64_t overruns_ = 0;
  int64_t lateness_ns_ = 0;
};

}  // namespace mf::realtime
