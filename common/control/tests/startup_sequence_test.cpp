#include "common/control/startup_sequence.hpp"

#include <gtest/gtest.h>

namespace mf::control {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(StartupSequence, SelfTestDrivesControlThenIntegrators) {
  StartupSequence s;
  StartupObservation o;
  o.sections_total = 8;
  o.now_ns = 1000 * kMs;
  o.sections_reporting = 7;
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.sections_reporting = 8;
  EXPECT_EQ(s.next(o), StartupAction::kRunSelfTest);
  s.action_taken(StartupAction::kRunSelfTest, o.now_ns);
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  s.self_test_done(true, "");
  EXPECT_EQ(s.next(o), StartupAction::kEnableDrives);
  s.action_taken(StartupAction::kEnableDrives, o.now_ns);
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.sections_drives_enabled = 8;
  EXPECT_EQ(s.next(o), StartupAction::kWait);  // drives up; now the pose
  o.pose_and_reference = true;
  EXPECT_EQ(s.next(o), StartupAction::kWait) << "the pose must first arrive steadily";
  o.now_ns += 500 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kEnableControl);
  s.action_taken(StartupAction::kEnableControl, o.now_ns);
  o.levitating = true;
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.now_ns += 100 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.now_ns += 250 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kEnableIntegrators);
  s.action_taken(StartupAction::kEnableIntegrators, o.now_ns);
  EXPECT_EQ(s.next(o), StartupAction::kDone);
}

TEST(StartupSequence, AFailedSelfTestNeverEnablesAnything) {
  StartupSequence s;
  StartupObservation o;
  o.sections_total = o.sections_reporting = 1;
  EXPECT_EQ(s.next(o), StartupAction::kRunSelfTest);
  s.action_taken(StartupAction::kRunSelfTest, o.now_ns);
  s.self_test_done(false, "section 0: drive 3 failed");
  EXPECT_EQ(s.next(o), StartupAction::kFailed);
  EXPECT_STREQ(s.failure(), "section 0: drive 3 failed");
  EXPECT_EQ(s.next(o), StartupAction::kFailed);
}

TEST(StartupSequence, TimeoutsAndShutoffsFail) {
  StartupSequence s;
  StartupObservation o;
  o.sections_total = 2;
  o.sections_reporting = 1;
  o.now_ns = 0;
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.now_ns = 31'000 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kFailed);

  StartupSequence t;
  o = {};
  o.sections_total = o.sections_reporting = o.sections_drives_enabled = 1;
  o.pose_and_reference = true;
  t.next(o);
  t.action_taken(StartupAction::kRunSelfTest, 0);
  t.self_test_done(true, "");
  t.next(o);
  t.action_taken(StartupAction::kEnableDrives, 0);
  t.next(o);
  t.next(o);
  o.now_ns = 600 * kMs;
  EXPECT_EQ(t.next(o), StartupAction::kEnableControl);
  t.action_taken(StartupAction::kEnableControl, 0);
  o.shut_off = true;
  EXPECT_EQ(t.next(o), StartupAction::kFailed);
}

// A pose that breaks off before it has been steady for pose_steady_s starts the wait again: the sequence never lifts
// off on a plant's or a camera's first uneven frames.
TEST(StartupSequence, LiftsOffOnlyOnAPoseSteadyForHalfASecond) {
  StartupSequence s;
  StartupObservation o;
  o.sections_total = o.sections_reporting = o.sections_drives_enabled = 1;
  s.next(o);
  s.action_taken(StartupAction::kRunSelfTest, 0);
  s.self_test_done(true, "");
  s.next(o);
  s.action_taken(StartupAction::kEnableDrives, 0);
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.pose_and_reference = true;
  o.now_ns = 100 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.now_ns = 400 * kMs;
  o.pose_and_reference = false;  // a gap in the frames
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.pose_and_reference = true;
  o.now_ns = 700 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kWait) << "steady since 0.7 s, not since 0.1 s";
  o.now_ns = 1150 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kWait);
  o.now_ns = 1200 * kMs;
  EXPECT_EQ(s.next(o), StartupAction::kEnableControl);
  StartupSequence never;
  StartupObservation n = o;
  n.now_ns = 0;
  never.next(n);
  never.action_taken(StartupAction::kRunSelfTest, 0);
  never.self_test_done(true, "");
  never.next(n);
  never.action_taken(StartupAction::kEnableDrives, 0);
  for (int64_t t = 0; t <= 11'000; t += 400) {  // fresh 0.4 s, then a gap, over and over
    n.now_ns = t * kMs;
    n.pose_and_reference = (t / 400) % 2 == 0;
    const auto a = never.next(n);
    ASSERT_NE(a, StartupAction::kEnableControl) << t;
    if (a == StartupAction::kFailed) {
      EXPECT_STREQ(never.failure(), "no steady pose or no reference");
      return;
    }
  }
  FAIL() << "an unsteady pose never failed the start-up";
}

}  // namespace
}  // namespace mf::control
