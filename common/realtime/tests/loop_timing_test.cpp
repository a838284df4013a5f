#include <gtest/gtest.h>
#include <time.h>

#include <thread>

#include "common/realtime/loop_stats.hpp"
#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/sample_clock.hpp"
#include "common/realtime/wakeup.hpp"

namespace mf::realtime {
namespace {

constexpr int64_t kMs = 1'000'000;

int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1'000'000'000 + t.tv_nsec;
}

TEST(SampleClock, ASampleStartsTheCycleButNotBeforeHalfAPeriodAndThePeriodStartsItAtTheLatest) {
  SampleClock clock(kMs, kMs / 2, 0);
  EXPECT_EQ(clock.earliest_ns(), kMs / 2);
  EXPECT_EQ(clock.latest_ns(), kMs);
  // A pose ready at 0.95 ms, its cycle started 30 µs later.
  EXPECT_EQ(clock.start(980'000, true, 950'000), 30'000);
  EXPECT_EQ(clock.latest_ns(), 1'980'000);
  // No pose: the period runs out and the cycle starts 40 µs after it.
  EXPECT_EQ(clock.start(2'020'000, false, 0), 40'000);
  // A pose ready 0.1 ms after that start waited for the spacing: due from the earliest start on.
  EXPECT_EQ(clock.start(2'530'000, true, 2'120'000), 2'530'000 - 2'520'000);
  EXPECT_FALSE(clock.last_overran());
  // A stalled host: two periods late is an overrun.
  clock.start(5'600'000, false, 0);
  EXPECT_TRUE(clock.last_overran());
  EXPECT_EQ(clock.overruns(), 1u);
}

TEST(LoopStats, PercentilesAndTheMaximumOverAllAndOverAWindow) {
  LoopStats stats;
  for (int i = 0; i < 98; ++i) stats.record(10'000, false);  // 10 µs
  stats.record(500'000, false);                              // 0.5 ms
  stats.record(3'500'000, true);                             // 3.5 ms, an overrun
  const auto first = stats.counts();
  auto s = stats.snapshot(first);
  EXPECT_EQ(s.cycles, 100u);
  EXPECT_EQ(s.overruns, 1u);
  EXPECT_DOUBLE_EQ(s.lateness_p50_us, 12);     // the 10-12 µs bin's upper edge
  EXPECT_DOUBLE_EQ(s.lateness_p99_us, 502);
  EXPECT_NEAR(s.lateness_max_us, 3500, 1e-9);  // exact
  for (int i = 0; i < 10; ++i) stats.record(40'000, false);
  const auto window = stats.snapshot(stats.counts(), &first);
  EXPECT_DOUBLE_EQ(window.lateness_p50_us, 42);
  EXPECT_DOUBLE_EQ(window.lateness_p99_us, 42);
  stats.record_input_gap(7 * kMs);
  stats.record_input_gap(2 * kMs);
  EXPECT_NEAR(stats.snapshot(stats.counts()).longest_input_gap_ms, 7, 1e-9);
}

TEST(LoopStats, EachWindowKeepsItsOwnLongestInputGapAndWhenItEnded) {
  LoopStats stats;
  stats.record_input_gap(2 * kMs);
  stats.record_input_gap(5 * kMs);
  stats.record_input_gap(1 * kMs);
  const auto first = stats.take_window_gap();
  EXPECT_EQ(first.gap_ns, 5 * kMs);
  EXPECT_GT(first.at_ns, 0);
  stats.record_input_gap(3 * kMs);  // shorter than the run's longest, the longest of its own window
  const auto second = stats.take_window_gap();
  EXPECT_EQ(second.gap_ns, 3 * kMs);
  EXPECT_GE(second.at_ns, first.at_ns);
  EXPECT_EQ(stats.take_window_gap().gap_ns, 0);  // nothing since
  EXPECT_NEAR(stats.snapshot(stats.counts()).longest_input_gap_ms, 5, 1e-9);
}

TEST(LoopStats, BinsCoverAMillisecondFinelyAndTwoHundredCoarsely) {
  EXPECT_EQ(LoopStats::bin_of(0), 0);
  EXPECT_EQ(LoopStats::bin_of(999'999), LoopStats::kFineBins - 1);
  EXPECT_EQ(LoopStats::bin_of(1'000'000), LoopStats::kFineBins);
  EXPECT_EQ(LoopStats::bin_of(199'999'999), LoopStats::kBins - 2);
  EXPECT_EQ(LoopStats::bin_of(5'000'000'000), LoopStats::kBins - 1);
}

TEST(PeriodicTimer, ItsDeadlinesLieOnTheHostsGrid) {
  PeriodicTimer timer(kHostGridNs);
  for (int i = 0; i < 20; ++i) {
    timer.wait_next();
    EXPECT_LE(timer.deadline_ns(), now_ns());
    EXPECT_EQ(timer.deadline_ns() % kHostGridNs, 0) << "deadline " << timer.deadline_ns();
    EXPECT_GE(timer.lateness_ns(), 0);
  }
  EXPECT_EQ(next_grid_point(1'000'000), 1'000'000);
  EXPECT_EQ(next_grid_point(1'000'001), 1'500'000);
}

TEST(Wakeup, APostWakesAWaitAndATimeoutPasses) {
  Wakeup w;
  EXPECT_FALSE(w.wait_for(std::chrono::milliseconds(5)));
  std::thread poster([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    w.post();
  });
  const int64_t start = now_ns();
  EXPECT_TRUE(w.wait_for(std::chrono::seconds(5)));
  EXPECT_LT(now_ns() - start, 2'000 * kMs);
  poster.join();
  w.post();
  w.post();
  EXPECT_TRUE(w.drain());
  EXPECT_FALSE(w.drain());
}

}  // namespace
}  // namespace mf::realtime
