#include <gtest/gtest.h>

#include "common/realtime/flow_priority.hpp"

namespace mf::realtime {
namespace {

// Each stage runs above every later one, from the datagram to the coils and the plant they drive.
TEST(FlowPriority, DescendsAlongThePosesFlow) {
  const char* flow[] = {"camera-gw", "pose-fusion", "controller", "amplifier", "sim", "planner"};
  for (size_t i = 1; i < std::size(flow); ++i)
    EXPECT_GT(loop_priority_of(flow[i - 1]), loop_priority_of(flow[i])) << flow[i - 1] << " against " << flow[i];
  EXPECT_EQ(loop_priority_of("camera-gw"), kHighestLoopPriority);
  EXPECT_EQ(loop_priority_of("laser-gw"), kHighestLoopPriority);
}

TEST(FlowPriority, AServiceOutsideTheFlowRunsAtTheLowestLoopPriority) {
  for (const char* service : {"planner", "supervisor", "", "camera", "pose-fusion-2"})
    EXPECT_EQ(loop_priority_of(service), kLowestLoopPriority) << service;
  EXPECT_LT(kLowestLoopPriority, kHighestLoopPriority);
}

}  // namespace
}  // namespace mf::realtime
