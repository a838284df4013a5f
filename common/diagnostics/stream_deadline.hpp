#pragma once
// A stream's deadline (deploy/topics.textproto, deadline_s), counted by its consumer instead of by DDS (the QoS
// file says why): one miss for every deadline period that passes without a sample, from the first sample on (a
// stream never received has nothing to miss: DESIGN.md, Fast DDS notes). sample() is the consumer's, check() may
// run on any other thread: both are lock-free and allocation-free. Times are CLOCK_MONOTONIC ns.
#include <atomic>
#include <cstdint>

namespace mf::diagnostics {

class StreamDeadline {
 public:
  explicit StreamDeadline(int64_t deadline_ns = 0) : deadline_ns_(deadline_ns) {}
  void set_deadline(int64_t deadline_ns) { deadline_ns_ = deadline_ns; }
  int64_t deadline_ns() const { return deadline_ns_; }

  // A sample came at `now_ns`.
  void sample(int64_t now_ns) { last_sample_ns_.store(now_ns, std::memory_order_relaxed); }

  // Counts the misses up to `now_ns`; returns how many are new since the last check.
  uint64_t check(int64_t now_ns) {
    const int64_t last = last_sample_ns_.load(std::memory_order_relaxed);
    if (deadline_ns_ <= 0 || last == 0) return 0;
    // Periods gone since that sample, minus those already counted for it.
    const uint64_t gone = now_ns > last ? static_cast<uint64_t>((now_ns - last) / deadline_ns_) : 0;
    if (last != counted_for_) {
      counted_for_ = last;
      counted_ = 0;
    }
    if (gone <= counted_) return 0;
    const uint64_t fresh = gone - counted_;
    counted_ = gone;
    total_.fetch_add(fresh, std::memory_order_relaxed);
    return fresh;
  }
  uint64_t missed() const { return total_.load(std::memory_order_relaxed); }

 private:
  int64_t deadline_ns_;
  std::atomic<int64_t> last_sample_ns_{0};
  std::atomic<uint64_t> total_{0};
  int64_t counted_for_ = 0;  // check()'s own: the sample whose gap it counted
  uint64_t counted_ = 0;
};

}  // namespace mf::diagnostics
