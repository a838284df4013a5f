#include "common/realtime/host_stall_probe.hpp"

#include <gtest/gtest.h>
#include <sched.h>

#include <chrono>
#include <thread>

#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

// A witness below a thread that takes its core for 3 ms at a time keeps each of those as one stall of about 3 ms;
// the one at 99 on the loops' core is what magfloor-soak runs, where only the host or the kernel can hold it.
TEST(HostStallProbe, KeepsEachTimeItsCoreWasHeldFromItAsOneStall) {
  ASSERT_TRUE(ThreadPolicy::instance().realtime_permitted()) << "the suite runs as root, with SCHED_FIFO";
  const int cpu = ThreadPolicy::instance().all_cpus().back();
  HostStallProbe probe({cpu, 10, 500'000});
  EXPECT_EQ(probe.snapshot().placement.find("SCHED_FIFO 10 on CPU " + std::to_string(cpu)), 0u)
      << probe.snapshot().placement;
  std::thread holder([cpu] {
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
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  holder.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto s = probe.snapshot();
  ASSERT_EQ(s.stalls.size(), 3u);
  for (const auto& stall : s.stalls) {
    EXPECT_GT(stall.late_ns, 1'500'000);
    EXPECT_LT(stall.late_ns, 4'500'000);
  }
  EXPECT_EQ(s.late_over_5ms, 0u);
  EXPECT_GT(s.wakeups, 100u);
}

}  // namespace
}  // namespace mf::realtime
