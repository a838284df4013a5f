// SpinWatch (spin_watch.hpp): a thread on its CPU all the time that never waits is found; a busy one that waits is not.
#include "common/realtime/spin_watch.hpp"

#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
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
