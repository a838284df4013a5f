// The gate between a writer's writes and Fast DDS 2.9's unlocked changes of its readers' filters (filter_gate.hpp).
// The race itself, between real processes, is dds_contract_test's AWriterLivesThroughFilteredReadersComingAndGoing.
#include "common/dds/filter_gate.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "common/dds/clock.hpp"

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
}

TEST(FilterGate, AChangeWaitsForTheWriteInFlight) {
  FilterGate gate;
  ASSERT_TRUE(gate.enter());
  std::atomic<int64_t> closed_ns{0};
  const int64_t start = monotonic_ns();
  std::thread change([&] {
    gate.close();
    closed_ns = monotonic_ns();
  });
  std::this_thread::sleep_for(300us);
  const int64_t left = monotonic_ns();
  gate.leave();
  change.join();
  EXPECT_GE(closed_ns.load(), left) << "the change went ahead while the write was in flight";
  EXPECT_LT(closed_ns.load() - start, kGateDrainNs + 50'000'000);
}

TEST(FilterGate, AChangeGoesAheadAfterItsDrainTimeIfAWriteNeverEnds) {
  FilterGate gate;
  ASSERT_TRUE(gate.enter());  // and never leaves: a writer preempted for good
  const int64_t start = monotonic_ns();
  gate.close();
  EXPECT_GE(monotonic_ns() - start, kGateDrainNs);
}

TEST(FilterGate, OneGatePerTopicType) {
  EXPECT_EQ(&filter_gate("mf::msg::MoverPose"), &filter_gate("mf::msg::MoverPose"));
  EXPECT_NE(&filter_gate("mf::msg::MoverPose"), &filter_gate("mf::msg::CoilTargets"));
}

}  // namespace
}  // namespace mf::dds
