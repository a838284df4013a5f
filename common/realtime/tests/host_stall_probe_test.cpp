#include "common/realtime/host_stall_probe.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <time.h>

#include <chrono>
#include <thread>
#include <vector>

#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

// A witness below a thread that takes its core for 3 ms at a time keeps each of those as one stall of about 3 ms,
// ending as the hold ends; the one at 99 on the loops' core is what magfloor-soak runs, where only the host or the
// kernel can hold it. (The host may hold this one too, beside the test's holds: a stall more is no failure.)
TEST(HostStallProbe, KeepsEachTimeItsCoreWasHeldFromItAsOneStall) {
  ASSERT_TRUE(ThreadPolicy::instance().realtime_permitted()) << "the suite runs as root, with SCHED_FIFO";
  const int cpu = ThreadPolicy::instance().all_cpus().back();
  HostStallProbe probe({cpu, 10, 500'000});
  EXPECT_EQ(probe.snapshot().placement.find("SCHED_FIFO 10 on CPU " + std::to_string(cpu)), 0u)
      << probe.snapshot().placement;
  std::vector<int64_t> hold_ends_ns;
  std::thread holder([cpu, &hold_ends_ns] {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_param p{};
    p.sched_priority = 20;
    ASSERT_EQ(sched_setaffinity(0, sizeof(set), &set), 0);
    ASSERT_EQ(sched_setscheduler(0, SCHED_FIFO, &p), 0);
    for (int i = 0; i < 3; ++i) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(3);
      while (std::chrono::steady_clock::now() < until) {
      }
      timespec wall{};
      clock_gettime(CLOCK_REALTIME, &wall);
      hold_ends_ns.push_back(static_cast<int64_t>(wall.tv_sec) * 1'000'000'000 + wall.tv_nsec);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  holder.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto s = probe.snapshot();
  ASSERT_EQ(hold_ends_ns.size(), 3u);
  for (const int64_t end : hold_ends_ns) {
    int kept = 0;
    for (const auto& stall : s.stalls)
      if (stall.at_ns >= end && stall.at_ns < end + 1'500'000) {
        ++kept;
        EXPECT_GT(stall.late_ns, 1'500'000);
        EXPECT_LT(stall.late_ns, 4'500'000);
      }
    EXPECT_EQ(kept, 1) << "the hold that ended at " << end << " ns";
  }
  EXPECT_GE(s.stalls.size(), 3u);
  EXPECT_GT(s.wakeups, 100u);
}

}  // namespace
}  // namespace mf::realtime
