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
  EXPECT_EQ(t.next(o), StartupAction::kEnableControl);
  t.action_taken(StartupAction::kEnableControl, 0);
  o.shut_off = true;
  EXPECT_EQ(t.next(o), StartupAction::kFailed);
}

}  // namespace
}  // namespace mf::control
