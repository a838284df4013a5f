// The gate between a writer's writes and Fast DDS 2.9's unlocked changes of its readers' filters (filter_gate.hpp).
// The race itself, between real processes, is dds_contract_test's AWriterLivesThroughFilteredReadersComingAndGoing.
#include "common/dds/filter_gate.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "common/dds/clock.hpp"
#include "common/realtime/thread_policy.hpp"

namespace mf::dds {
namespace {

using namespace std::chrono_literals;

TEST(FilterGate, AnOpenGateLetsWritesThrough) {
  FilterGate gate;
  ASSERT_TRUE(gate.enter());
  gate.leave();
  EXPECT_EQ(gate.skipped(), 0u);
}

TEST(FilterGate, AClosedGateSkipsWritesUntilTheMatchChangeOpensIt) {
  FilterGate gate;
  gate.close();
  EXPECT_FALSE(gate.enter());
  EXPECT_FALSE(gate.enter());
  EXPECT_EQ(gate.skipped(), 2u);
  gate.open();
  ASSERT_TRUE(gate.enter());
  gate.leave();
}

TEST(FilterGate, AGateNobodyOpensOpensItselfAfterItsStaleTime) {
  FilterGate gate;
  gate.close();
  EXPECT_FALSE(gate.enter());
  std::this_thread::sleep_for(std::chrono::nanoseconds(kGateStaleNs) + 1ms);
  ASSERT_TRUE(gate.enter());
  gate.leave();
  gate.open();  // this thread's scheduling back (close raised it)
}

// A writer preempted mid-write beside a busy process held one for milliseconds, and a change that went ahead after
// a 1 ms drain killed it (SIGSEGV, the contract case beside a busy loop).
TEST(FilterGate, AChangeWaitsForTheWriteInFlight) {
  FilterGate gate;
  ASSERT_TRUE(gate.enter());
  std::atomic<int64_t> closed_ns{0};
  std::thread change([&] {
    gate.close();
    closed_ns = monotonic_ns();
  });
  std::this_thread::sleep_for(5ms);
  const int64_t left = monotonic_ns();
  gate.leave();
  change.join();
  EXPECT_GE(closed_ns.load(), left) << "the change went ahead while the write was in flight";
  EXPECT_EQ(gate.forced(), 0u);
}

// A write that never ends (blocked inside Fast DDS) must not stop the discovery thread for ever: the change waits
// kGateDrainLimitNs, says so and goes ahead.
TEST(FilterGate, AChangeGoesAheadAfterItsLimitWhenAWriteNeverEnds) {
  FilterGate gate("mf::msg::MoverPose");
  ASSERT_TRUE(gate.enter());
  const int64_t start = monotonic_ns();
  std::thread([&] {
    gate.close();
    gate.open();
  }).join();
  const int64_t waited = monotonic_ns() - start;
  EXPECT_GE(waited, kGateDrainLimitNs);
  EXPECT_LT(waited, 3 * kGateDrainLimitNs);
  EXPECT_EQ(gate.forced(), 1u);
  gate.leave();
}

TEST(FilterGate, AWriterThatKeepsFindingItClosedDoesNotHoldTheChangeUp) {
  FilterGate gate;
  gate.close();
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    while (!stop) {
      if (gate.enter()) gate.leave();
    }
  });
  const int64_t start = monotonic_ns();
  for (int i = 0; i < 100; ++i) gate.close();  // each drains while the writer hammers the gate
  EXPECT_LT(monotonic_ns() - start, 50'000'000);
  gate.open();
  stop = true;
  writer.join();
}

TEST(FilterGate, TheChangingThreadRunsAboveTheLoopsUntilItOpensAGate) {
  FilterGate gate;
  sched_param before{}, during{}, after{};
  sched_getparam(0, &before);
  gate.close();
  sched_getparam(0, &during);
  const bool permitted = sched_getscheduler(0) == SCHED_FIFO;
  gate.open();
  sched_getparam(0, &after);
  if (permitted) {
    EXPECT_EQ(during.sched_priority, kGateChangePriority);
  }
  EXPECT_EQ(after.sched_priority, before.sched_priority);
  for (const char* service : {"camera-gw", "laser-gw", "pose-fusion", "controller", "amplifier", "sim", "planner"})
    EXPECT_GT(kGateChangePriority, mf::realtime::loop_priority_of(service)) << service;
}

// A service places its DDS threads as it becomes active, while discovery may be in the middle of a change: the
// change's end keeps the placement rather than the scheduling the thread had before it (traced: an amplifier's
// discovery thread left at normal priority so, starved by the loops, its section's targets 25 ms late).
TEST(FilterGate, APlacementWhileTheGateIsClosedOutlastsTheChange) {
  FilterGate gate;
  std::atomic<pid_t> tid{0};
  std::atomic<bool> placed{false};
  int policy_after = -1;
  sched_param after{};
  std::thread discovery([&] {
    sched_param normal{};
    sched_setscheduler(0, SCHED_OTHER, &normal);  // as Fast DDS starts its threads
    gate.close();
    tid = static_cast<pid_t>(syscall(SYS_gettid));
    while (!placed) std::this_thread::sleep_for(1ms);
    gate.open();
    policy_after = sched_getscheduler(0);
    sched_getparam(0, &after);
  });
  while (tid == 0) std::this_thread::sleep_for(1ms);
  const auto placement =
      mf::realtime::ThreadPolicy::instance().place(tid, "test-transport", mf::realtime::ThreadClass::kTransport);
  placed = true;
  discovery.join();
  EXPECT_EQ(policy_after, placement.realtime ? SCHED_FIFO : SCHED_OTHER);
  EXPECT_EQ(after.sched_priority, placement.realtime ? placement.priority : 0);
  if (mf::realtime::ThreadPolicy::instance().realtime_permitted()) {
    EXPECT_TRUE(placement.realtime) << placement.text();
  }
}

TEST(FilterGate, OnlyTheThreadThatClosedAGateOpensIt) {
  FilterGate gate;
  gate.close();
  std::thread([&] { gate.open(); }).join();  // another discovery thread's match callback
  EXPECT_FALSE(gate.enter());
  gate.open();
  ASSERT_TRUE(gate.enter());
  gate.leave();
}

TEST(FilterGate, OneGatePerTopicType) {
  EXPECT_EQ(&filter_gate("mf::msg::MoverPose"), &filter_gate("mf::msg::MoverPose"));
  EXPECT_NE(&filter_gate("mf::msg::MoverPose"), &filter_gate("mf::msg::CoilTargets"));
}

}  // namespace
}  // namespace mf::dds
