// SpinWatch (spin_watch.hpp): a thread on its CPU all the time that never waits is found; a busy one that waits is not.
#include "common/realtime/spin_watch.hpp"

#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <chrono>
#include <thread>

namespace mf::realtime {
namespace {

constexpr int64_t kWindow = SpinWatch::kWindowNs;

ThreadUsage usage(pid_t tid, int64_t cpu_ns, uint64_t switches) { return {tid, cpu_ns, switches}; }

TEST(SpinWatch, NothingIsFoundBeforeAWindowHasClosed) {
  SpinWatch w;
  EXPECT_TRUE(w.update(0, {usage(7, 0, 0)}).empty());
  EXPECT_TRUE(w.update(kWindow / 2, {usage(7, kWindow / 2, 0)}).empty());
}

TEST(SpinWatch, AThreadOnItsCpuThatNeverWaitsIsFoundOnceWhileItSpins) {
  SpinWatch w;
  w.update(0, {usage(7, 0, 100), usage(8, 0, 100)});
  const auto first = w.update(kWindow, {usage(7, kWindow * 95 / 100, 100), usage(8, kWindow / 100, 900)});
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].tid, 7);
  EXPECT_NEAR(first[0].share, 0.95, 1e-9);
  EXPECT_EQ(first[0].switches, 0u);
  EXPECT_TRUE(w.update(2 * kWindow, {usage(7, 2 * kWindow, 100), usage(8, kWindow / 50, 1700)}).empty())
      << "said once while it keeps spinning";
}

TEST(SpinWatch, AThreadFoundAgainAfterItWaitedInBetween) {
  SpinWatch w;
  w.update(0, {usage(7, 0, 0)});
  EXPECT_EQ(w.update(kWindow, {usage(7, kWindow, 0)}).size(), 1u);
  EXPECT_TRUE(w.update(2 * kWindow, {usage(7, kWindow + kWindow / 10, 400)}).empty());
  EXPECT_EQ(w.update(3 * kWindow, {usage(7, 2 * kWindow + kWindow / 10, 400)}).size(), 1u);
}

TEST(SpinWatch, ABusyThreadThatWaitsBetweenMessagesIsNotSpinning) {
  SpinWatch w;
  w.update(0, {usage(7, 0, 0)});
  EXPECT_TRUE(w.update(kWindow, {usage(7, kWindow * 99 / 100, SpinWatch::kMaxSwitches)}).empty());
}

TEST(SpinWatch, AThreadFirstSeenInThisWindowIsMeasuredFromTheNext) {
  SpinWatch w;
  w.update(0, {usage(7, 0, 0)});
  EXPECT_TRUE(w.update(kWindow, {usage(7, 0, 10), usage(9, 50 * kWindow, 0)}).empty());
  EXPECT_EQ(w.update(2 * kWindow, {usage(7, 0, 10), usage(9, 51 * kWindow, 0)}).size(), 1u);
}

// The spinner runs SCHED_FIFO until it is found, so it must be found before the kernel's real-time runtime for the
// second is spent (sched_rt_runtime_us: then every real-time thread on that CPU stops until the second ends). The
// service looks every tenth of a second at most (its command thread); the spin starts at any point of a window,
// after a thread that was busy a twentieth of the time and waited a thousand times a second.
TEST(SpinWatch, ASpinIsFoundBeforeTheKernelWouldThrottleItsCpu) {
  int64_t runtime_us = 950'000;  // the kernel's default; -1 (no throttling) leaves it
  if (FILE* f = std::fopen("/proc/sys/kernel/sched_rt_runtime_us", "r")) {
    long v = 0;
    if (std::fscanf(f, "%ld", &v) == 1 && v > 0) runtime_us = v;
    std::fclose(f);
  }
  constexpr int64_t kLookNs = 100'000'000;
  int64_t slowest_ns = 0;
  for (int64_t start_ns = 0; start_ns < 2 * kWindow; start_ns += kWindow / 25) {
    SpinWatch w;
    auto at = [&](int64_t t) {
      const int64_t before = std::min(t, start_ns);
      return usage(7, before / 20 + std::max<int64_t>(0, t - start_ns), static_cast<uint64_t>(before / 1'000'000));
    };
    int64_t found_ns = -1;
    for (int64_t t = 0; t < start_ns + 10 * kWindow && found_ns < 0; t += kLookNs)
      if (!w.update(t, {at(t)}).empty()) found_ns = t;
    ASSERT_GE(found_ns, start_ns) << "a spin starting " << start_ns / 1'000'000 << " ms in was not found";
    slowest_ns = std::max(slowest_ns, found_ns - start_ns);
  }
  EXPECT_LT(slowest_ns, runtime_us * 1000) << "found " << slowest_ns / 1'000'000 << " ms after it started, the kernel "
                                           << "throttles at " << runtime_us / 1000 << " ms";
}

// The kernel's own counts, as the watch reads them: a thread that spins gains CPU time without waiting; one that
// sleeps waits each time.
TEST(SpinWatch, ReadsAThreadsCpuTimeAndWaitsFromProc) {
  std::atomic<bool> stop{false};
  std::atomic<pid_t> spinner_tid{0}, sleeper_tid{0};
  std::thread spinner([&] {
    spinner_tid = static_cast<pid_t>(syscall(SYS_gettid));
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  std::thread sleeper([&] {
    sleeper_tid = static_cast<pid_t>(syscall(SYS_gettid));
    while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  while (!spinner_tid || !sleeper_tid) std::this_thread::yield();
  ThreadUsage spin0, sleep0, spin1, sleep1;
  ASSERT_TRUE(read_thread_usage(spinner_tid, spin0));
  ASSERT_TRUE(read_thread_usage(sleeper_tid, sleep0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(read_thread_usage(spinner_tid, spin1));
  ASSERT_TRUE(read_thread_usage(sleeper_tid, sleep1));
  stop = true;
  spinner.join();
  sleeper.join();
  EXPECT_GT(spin1.cpu_ns, spin0.cpu_ns);
  EXPECT_GT(sleep1.voluntary_switches, sleep0.voluntary_switches + 20) << "a 1 ms sleep is a wait, ~200 of them";
  ThreadUsage gone;
  EXPECT_FALSE(read_thread_usage(spinner_tid, gone)) << "a thread that ended";
}

}  // namespace
}  // namespace mf::realtime
