#include <gtest/gtest.h>

#include <vector>

#include "common/drive/feedback_schedule.hpp"

namespace mf::drive {
namespace {

constexpr int64_t kCycleNs = 500'000;  // 2 kHz

struct Section {
  SectionOutputs out;
  std::vector<DriveFeedback> fb = std::vector<DriveFeedback>(4);
  FeedbackSchedule schedule;
  uint64_t cycle = 0;
  int publishes = 0, reports = 0;
  FeedbackDecision step() {
    ++cycle;
    const auto d = schedule.next(cycle, static_cast<int64_t>(cycle) * kCycleNs, out, fb.data(), 4, 1496);
    publishes += d.publish;
    reports += d.report;
    return d;
  }
  void run(int cycles) {
    publishes = reports = 0;
    for (int i = 0; i < cycles; ++i) step();
  }
};

TEST(FeedbackSchedule, ASectionFollowingTargetsPublishesAtOneKilohertzAndReportsAtOneHundredHertz) {
  Section s;
  s.out.state = SectionState::kActive;
  s.fb[0].actual_ticks[0] = 2000;
  s.step();
  s.run(2000);  // 1 s
  EXPECT_EQ(s.publishes, 1000);
  EXPECT_NEAR(s.reports, 100, 1);
  EXPECT_FALSE(s.schedule.resting());
  EXPECT_TRUE(s.schedule.carrying());
  s.fb[0].actual_ticks[0] = 0;  // active, but no coil carries current: no mover held up
  s.step();
  EXPECT_FALSE(s.schedule.carrying());
  s.fb[0].actual_ticks[0] = 2000;
  s.out.state = SectionState::kFailsafe;  // ramping down on its own: nothing an operator command could drop
  s.step();
  EXPECT_FALSE(s.schedule.carrying());
}

TEST(FeedbackSchedule, ARestingSectionPublishesOnlyItsReportsAndSaysItRests) {
  Section s;
  s.out.state = SectionState::kIdle;
  s.run(100);
  s.run(2000);
  EXPECT_NEAR(s.publishes, 100, 1);
  EXPECT_EQ(s.publishes, s.reports);
  EXPECT_TRUE(s.schedule.resting());
  // A coil still ramping down after a release is not rest: the plant must see it go to 0 A.
  s.fb[1].actual_ticks[1] = -300;
  s.run(10);
  EXPECT_FALSE(s.schedule.resting());
  EXPECT_EQ(s.publishes, 5);  // 1 kHz again
}

TEST(FeedbackSchedule, AStateChangeGoesOutAtOnceAsAReport) {
  Section s;
  s.out.state = SectionState::kIdle;
  s.run(200);
  ASSERT_TRUE(s.schedule.resting());
  s.fb[2].state = DriveState::kOperationEnabled;  // a drive enabled
  auto d = s.step();
  EXPECT_TRUE(d.publish);
  EXPECT_TRUE(d.report);
  EXPECT_FALSE(s.schedule.resting());
  s.out.state = SectionState::kFailsafe;
  d = s.step();
  EXPECT_TRUE(d.report);
  d = s.step();
  EXPECT_FALSE(d.report);
}

}  // namespace
}  // namespace mf::drive
