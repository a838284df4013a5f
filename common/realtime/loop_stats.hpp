#pragma once
// How late each cycle of a loop started, counted by the loop and read by another thread: a fixed histogram of
// relaxed atomic counters (2 µs bins up to 1 ms, 1 ms bins up to 200 ms, one beyond), the exact maximum, overruns
// and the longest gap between two inputs. The loop's record() never waits and never allocates; snapshot() may run
// on any thread at any time, and percentiles come from the counts (to a bin's upper edge).
#include <array>
#include <atomic>
#include <cstdint>
#include <ctime>

namespace mf::realtime {

struct LoopSnapshot {
  uint64_t cycles = 0;
  uint64_t overruns = 0;        // cycles that started a period or more late
  double lateness_p50_us = 0;
  double lateness_p99_us = 0;
  double lateness_max_us = 0;
  double longest_input_gap_ms = 0;  // the longest time without a new input (a pose, a target)
  int64_t lateness_max_at_ns = 0;    // when (CLOCK_REALTIME) the latest cycle and the longest gap came, 0: none yet
  int64_t longest_input_gap_at_ns = 0;
};

class LoopStats {
 public:
  static constexpr int kFineBins = 500;      // 2 µs each: 0..1 ms
  static constexpr int kCoarseBins = 199;    // 1 ms each: 1..200 ms
  static constexpr int kBins = kFineBins + kCoarseBins + 1;

  // One cycle that started `lateness_ns` after it was due; `overran`: a period or more.
  void record(int64_t lateness_ns, bool overran) {
    const int64_t ns = lateness_ns < 0 ? 0 : lateness_ns;
    bins_[bin_of(ns)].fetch_add(1, std::memory_order_relaxed);
    cycles_.fetch_add(1, std::memory_order_relaxed);
    if (overran) overruns_.fetch_add(1, std::memory_order_relaxed);
    if (raise(max_ns_, ns)) max_at_ns_.store(wall_now_ns(), std::memory_order_relaxed);
  }
  // The loop went `gap_ns` without a new input before this one.
  void record_input_gap(int64_t gap_ns) {
    if (gap_ns <= window_gap_ns_.load(std::memory_order_relaxed) && gap_ns <= max_gap_ns_.load(std::memory_order_relaxed))
      return;
    const int64_t now = wall_now_ns();
    if (raise(max_gap_ns_, gap_ns)) max_gap_at_ns_.store(now, std::memory_order_relaxed);
    if (raise(window_gap_ns_, gap_ns)) window_gap_at_ns_.store(now, std::memory_order_relaxed);
  }
  // The longest input gap since the last call, and when (CLOCK_REALTIME) it ended; starts the next window. One
  // reader only (the service's report, once a second): a gap recorded during the call may land in either window.
  struct WindowGap {
    int64_t gap_ns = 0;
    int64_t at_ns = 0;
  };
  WindowGap take_window_gap() {
    WindowGap g;
    g.at_ns = window_gap_at_ns_.load(std::memory_order_relaxed);
    g.gap_ns = window_gap_ns_.exchange(0, std::memory_order_relaxed);
    return g;
  }

  // Counts since start; `since` (an earlier snapshot's counts, from counts()) gives the window after it.
  using Counts = std::array<uint32_t, kBins>;
  Counts counts() const {
    Counts c{};
    for (int i = 0; i < kBins; ++i) c[i] = bins_[i].load(std::memory_order_relaxed);
    return c;
  }
  LoopSnapshot snapshot(const Counts& now, const Counts* since = nullptr) const {
    LoopSnapshot s;
    uint64_t total = 0;
    for (int i = 0; i < kBins; ++i) total += now[i] - (since ? (*since)[i] : 0);
    s.cycles = cycles_.load(std::memory_order_relaxed);
    s.overruns = overruns_.load(std::memory_order_relaxed);
    s.lateness_p50_us = percentile_us(now, since, total, 0.50);
    s.lateness_p99_us = percentile_us(now, since, total, 0.99);
    s.lateness_max_us = static_cast<double>(max_ns_.load(std::memory_order_relaxed)) * 1e-3;
    s.longest_input_gap_ms = static_cast<double>(max_gap_ns_.load(std::memory_order_relaxed)) * 1e-6;
    s.lateness_max_at_ns = max_at_ns_.load(std::memory_order_relaxed);
    s.longest_input_gap_at_ns = max_gap_at_ns_.load(std::memory_order_relaxed);
    return s;
  }

  static int bin_of(int64_t ns) {
    if (ns < 1'000'000) return static_cast<int>(ns / 2'000);
    if (ns < 200'000'000) return kFineBins + static_cast<int>((ns - 1'000'000) / 1'000'000);
    return kBins - 1;
  }
  // The upper edge of a bin, µs (the last one's lower edge).
  static double bin_upper_us(int bin) {
    if (bin < kFineBins) return 2.0 * (bin + 1);
    if (bin < kFineBins + kCoarseBins) return 1000.0 * (bin - kFineBins + 2);
    return 200'000.0;
  }

 private:
  // True if `v` became the new maximum.
  static bool raise(std::atomic<int64_t>& a, int64_t v) {
    int64_t old = a.load(std::memory_order_relaxed);
    while (v > old)
      if (a.compare_exchange_weak(old, v, std::memory_order_relaxed)) return true;
    return false;
  }
  static int64_t wall_now_ns() {
    timespec t{};
    clock_gettime(CLOCK_REALTIME, &t);
    return static_cast<int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
  }
  static double percentile_us(const Counts& now, const Counts* since, uint64_t total, double q) {
    if (total == 0) return 0;
    const auto rank = static_cast<uint64_t>(q * static_cast<double>(total - 1));
    uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
      seen += now[i] - (since ? (*since)[i] : 0);
      if (seen > rank) return bin_upper_us(i);
    }
    return bin_upper_us(kBins - 1);
  }

  std::array<std::atomic<uint32_t>, kBins> bins_{};
  std::atomic<uint64_t> cycles_{0};
  std::atomic<uint64_t> overruns_{0};
  std::atomic<int64_t> max_ns_{0};
  std::atomic<int64_t> max_gap_ns_{0};
  std::atomic<int64_t> max_at_ns_{0};
  std::atomic<int64_t> max_gap_at_ns_{0};
  std::atomic<int64_t> window_gap_ns_{0};
  std::atomic<int64_t> window_gap_at_ns_{0};
};

}  // namespace mf::realtime
