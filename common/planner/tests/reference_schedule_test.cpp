#include <gtest/gtest.h>

#include "common/planner/reference_schedule.hpp"

namespace mf::planner {
namespace {

constexpr int64_t kStepNs = 1'000'000;

TEST(ReferenceSchedule, EveryStepWhileItMovesAndEveryTwentyMillisecondsWhileItHolds) {
  ReferenceSchedule schedule;
  PlannerOutput out;
  int published = 0;
  for (int k = 0; k < 1000; ++k) published += schedule.due(out, k * kStepNs);  // holding: 1 s
  EXPECT_EQ(published, 50);
  published = 0;
  for (int k = 1000; k < 1100; ++k) {  // a ramp: every step changes
    out.position[0] += 1e-4;
    published += schedule.due(out, k * kStepNs);
  }
  EXPECT_EQ(published, 100);
  out.mode = Mode::kMoving;  // a mode change alone goes out at once
  EXPECT_TRUE(schedule.due(out, 1100 * kStepNs));
  EXPECT_FALSE(schedule.due(out, 1101 * kStepNs));
  out.feedforward[2] = 3;  // so does a feed-forward
  EXPECT_TRUE(schedule.due(out, 1102 * kStepNs));
}

}  // namespace
}  // namespace mf::planner
