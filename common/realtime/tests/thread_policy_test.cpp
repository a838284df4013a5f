#include <gtest/gtest.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "common/realtime/flow_priority.hpp"
#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

pid_t tid() { return static_cast<pid_t>(syscall(SYS_gettid)); }

TEST(CpuList, ParsesRangesAndListsAndRefusesTheRest) {
  EXPECT_EQ(parse_cpu_list("1"), (std::vector<int>{1}));
  EXPECT_EQ(parse_cpu_list("0,2-4"), (std::vector<int>{0, 2, 3, 4}));
  EXPECT_EQ(parse_cpu_list("3-1"), std::vector<int>{});
  EXPECT_EQ(parse_cpu_list("x"), std::vector<int>{});
  EXPECT_EQ(parse_cpu_list("1,"), std::vector<int>{});
  EXPECT_EQ(cpu_list_text({0, 2, 3, 4, 7}), "0,2-4,7");
}

// Where the host grants real time (root here, as in CI), loops get SCHED_FIFO on the real-time cores; where it
// does not, they stay normal and say why.
TEST(ThreadPolicy, LoopsRunRealTimeOnTheRealTimeCoresAndHelpersAnywhereAtNormalPriority) {
  auto& policy = ThreadPolicy::instance();
  Placement loop, helper;
  int loop_policy = -1, inherited_policy = -1, helper_policy = -1, helper_nice = 0;
  std::thread([&] {
    loop = policy.enter("test-loop", ThreadClass::kLoop);
    loop_policy = sched_getscheduler(tid());
    std::thread([&] {
      inherited_policy = sched_getscheduler(tid());  // a thread inherits its creator's scheduling until placed
      helper = policy.enter("test-helper", ThreadClass::kHelper);
      helper_policy = sched_getscheduler(tid());
      helper_nice = getpriority(PRIO_PROCESS, static_cast<id_t>(tid()));
    }).join();
  }).join();
  if (policy.realtime_permitted()) {
    EXPECT_TRUE(loop.realtime) << loop.note;
    EXPECT_EQ(loop.priority, policy.loop_priority());
    EXPECT_EQ(loop_policy, SCHED_FIFO);
    EXPECT_EQ(inherited_policy, SCHED_FIFO);
    EXPECT_EQ(loop.cpus, cpu_list_text(policy.realtime_cpus()));
  } else {
    EXPECT_FALSE(loop.realtime);
    EXPECT_NE(loop.note.find("permission"), std::string::npos) << loop.note;
  }
  EXPECT_FALSE(helper.realtime);
  EXPECT_EQ(helper_policy, SCHED_OTHER);
  if (policy.realtime_permitted()) {  // normal scheduling, but ahead of an ordinary busy process (kHelperNice)
    EXPECT_EQ(helper_nice, kHelperNice);
    EXPECT_EQ(helper.nice, kHelperNice);
    EXPECT_NE(helper.text().find("normal scheduling, nice -10"), std::string::npos) << helper.text();
  }
  EXPECT_EQ(helper.cpus, cpu_list_text(policy.all_cpus()));
}

// DDS's own threads: the lowest real-time priority, off the loops' cores, so that no normal thread preempts one
// holding a lock a loop waits for, and no loop waits behind one on its own core.
TEST(ThreadPolicy, TransportThreadsRunAtTheLowestRealTimePriorityOffTheLoopsCores) {
  auto& policy = ThreadPolicy::instance();
  Placement transport;
  int transport_policy = -1;
  std::thread([&] {
    transport = policy.place(tid(), "test-transport", ThreadClass::kTransport);
    transport_policy = sched_getscheduler(tid());
  }).join();
  EXPECT_EQ(transport.cpus, cpu_list_text(policy.other_cpus()));
  if (policy.all_cpus().size() > policy.realtime_cpus().size()) {
    for (int c : policy.realtime_cpus())
      EXPECT_EQ(std::count(policy.other_cpus().begin(), policy.other_cpus().end(), c), 0) << "CPU " << c;
  }
  if (policy.realtime_permitted()) {
    EXPECT_TRUE(transport.realtime) << transport.note;
    EXPECT_EQ(transport.priority, kTransportPriority);
    EXPECT_LT(kTransportPriority, kLowestLoopPriority);
    EXPECT_EQ(transport_policy, SCHED_FIFO);
    EXPECT_EQ(transport.text().rfind("transport, SCHED_FIFO 1 on CPU ", 0), 0u) << transport.text();
  } else {
    EXPECT_FALSE(transport.realtime);
    EXPECT_EQ(transport_policy, SCHED_OTHER);
  }
}

// A service's loops and feeds take its rank in the pose's flow, and a thread placed again (the filter gate giving
// back its own) gets the rank it has now.
TEST(ThreadPolicy, LoopsAndFeedsTakeTheirServicesRankInThePosesFlow) {
  auto& policy = ThreadPolicy::instance();
  policy.set_service("pose-fusion");
  EXPECT_EQ(policy.loop_priority(), loop_priority_of("pose-fusion"));
  Placement loop, feed;
  int loop_priority = -1, feed_priority = -1, replaced_priority = -1;
  std::thread([&] {
    loop = policy.enter("test-fusion", ThreadClass::kLoop);
    sched_param p{};
    sched_getparam(0, &p);
    loop_priority = p.sched_priority;
    std::thread([&] {
      feed = policy.place(tid(), "test-feed", ThreadClass::kFeed);
      sched_param f{};
      sched_getparam(0, &f);
      feed_priority = f.sched_priority;
    }).join();
    policy.set_service("planner");
    policy.reapply_own();
    sched_getparam(0, &p);
    replaced_priority = p.sched_priority;
  }).join();
  policy.set_service("");
  EXPECT_EQ(policy.loop_priority(), kLowestLoopPriority);
  if (policy.realtime_permitted()) {
    EXPECT_EQ(loop.priority, loop_priority_of("pose-fusion"));
    EXPECT_EQ(loop_priority, loop_priority_of("pose-fusion"));
    EXPECT_EQ(feed_priority, loop_priority_of("pose-fusion"));
    EXPECT_EQ(loop.text().rfind("loop, SCHED_FIFO 84 on CPU ", 0), 0u) << loop.text();
    EXPECT_EQ(replaced_priority, kLowestLoopPriority);
  } else {  // normal scheduling has no SCHED_FIFO priority
    EXPECT_FALSE(loop.realtime);
    EXPECT_EQ(loop_priority, 0);
    EXPECT_EQ(feed_priority, 0);
  }
}

TEST(ThreadPolicy, SettlesThreadsNobodyPlacedAsHelpersAndListsThemAll) {
  auto& policy = ThreadPolicy::instance();
  std::atomic<bool> stop{false};
  std::atomic<pid_t> orphan{0};
  std::thread maker([&] {
    const Placement loop = policy.enter("test-maker", ThreadClass::kLoop);
    std::thread t([&] {
      orphan = tid();
      while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
    while (!orphan) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(sched_getscheduler(orphan), loop.realtime ? SCHED_FIFO : SCHED_OTHER);
    EXPECT_GE(policy.settle_unplaced(), loop.realtime ? 1 : 0);
    EXPECT_EQ(sched_getscheduler(orphan), SCHED_OTHER);
    const std::string table = policy.table();
    EXPECT_NE(table.find("test-maker"), std::string::npos) << table;
    EXPECT_NE(table.find(std::to_string(orphan.load())), std::string::npos) << table;
    stop = true;
    t.join();
  });
  maker.join();
}

TEST(ThreadPolicy, LocksMemoryOnceAndSaysWhatItGot) {
  const std::string first = ThreadPolicy::instance().lock_memory();
  EXPECT_EQ(ThreadPolicy::instance().lock_memory(), first);
  if (geteuid() == 0) EXPECT_EQ(first, "memory locked as touched (mlockall, MCL_ONFAULT)");
  else EXPECT_NE(first.find("memory not locked"), std::string::npos) << first;
}

}  // namespace
}  // namespace mf::realtime
