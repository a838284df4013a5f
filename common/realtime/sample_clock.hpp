#pragma once
// The schedule of a loop that its input samples drive (the controller's cycle, woken by each pose): a cycle
// starts as soon as a new sample has come, but no sooner than `min_spacing` after the last start, and one period
// after the last start at the latest, sample or not. So the cycle follows the sensor without the wait for a
// clock tick of its own (half a period on average), and keeps its rate when the sensor runs slower or skips a
// frame: the thesis's controller ran at 1000 Hz with the 500 Hz lasers too (§4.3), and counts a stale pose in
// those cycles (§3.4.2). Times are CLOCK_MONOTONIC ns.
#include <cstdint>

namespace mf::realtime {

class SampleClock {
 public:
  SampleClock(int64_t period_ns, int64_t min_spacing_ns, int64_t now_ns)
      : period_ns_(period_ns), min_spacing_ns_(min_spacing_ns), last_start_ns_(now_ns) {}

  // The next cycle does not start before this (a sample that came early waits)...
  int64_t earliest_ns() const { return last_start_ns_ + min_spacing_ns_; }
  // ...and starts by this, whether a sample came or not.
  int64_t latest_ns() const { return last_start_ns_ + period_ns_; }

  // A cycle starts now. Returns how late it started: after `due_ns` (when its sample was ready) for one a sample
  // started, after latest_ns() for one the period started. A start a period or more after its due time is an
  // overrun; a host that stalled longer than a period restarts the schedule from now.
  int64_t start(int64_t now_ns, bool by_sample, int64_t due_ns) {
    const int64_t due = by_sample ? (due_ns > earliest_ns() ? due_ns : earliest_ns()) : latest_ns();
    const int64_t late = now_ns - due;
    last_overran_ = late >= period_ns_;
    if (last_overran_) ++overruns_;
    last_start_ns_ = now_ns;
    return late;
  }
  bool last_overran() const { return last_overran_; }
  uint64_t overruns() const { return overruns_; }
  int64_t period_ns() const { return period_ns_; }

 private:
  int64_t period_ns_;
  int64_t min_spacing_ns_;
  int64_t last_start_ns_;
  uint64_t overruns_ = 0;
  bool last_overran_ = false;
};

}  // namespace mf::realtime
