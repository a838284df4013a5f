#include <gtest/gtest.h>

#include "common/diagnostics/soak_report.hpp"

namespace mf::diagnostics {
namespace {

SoakReport quiet() {
  SoakReport r;
  r.installation = "prototype64-camera";
  r.minutes = 60;
  r.motions = 120;
  r.diagnostics_rounds = 60;
  r.memory.push_back({"controller/0", 30000, 31000, 31400, false});
  r.loops.push_back({"controller/0", "cycle", 3'600'000, 2, 40, 180, 2500, 2.1});
  return r;
}

TEST(SoakReport, AQuietHourPasses) {
  const auto r = quiet();
  EXPECT_TRUE(r.failures().empty());
  EXPECT_TRUE(r.to_json()["passed"].get<bool>());
  EXPECT_NE(r.to_text().find("PASSED"), std::string::npos);
  EXPECT_NE(r.to_text().find("+400 kB"), std::string::npos);
}

TEST(SoakReport, SaysWhatEachServiceAndAllCostInCpu) {
  auto r = quiet();
  r.memory[0].cpu_percent = 9.5;
  r.memory[0].realtime_cpu_percent = 7.25;
  r.memory.push_back({"sim", 50000, 50000, 50100, false, 12.0, 11.0});
  const std::string t = r.to_text();
  EXPECT_NE(t.find("cpu   9.5 %  rt   7.2 %"), std::string::npos) << t;
  EXPECT_NE(t.find("cpu  21.5 %  rt  18.2 %"), std::string::npos) << t;  // all of them
  EXPECT_DOUBLE_EQ(r.to_json()["memory"][1]["cpu_percent"].get<double>(), 12.0);
}

TEST(SoakReport, AShutOffAFailSafeAGrowingServiceOrAMissingOneFails) {
  auto r = quiet();
  r.shutoffs = 1;
  r.failsafes = 2;
  r.memory.push_back({"amplifier/0", 20000, 20000, 21100, false});  // 1100 kB after the first minute
  r.memory.push_back({"sim", 50000, 50000, 0, true});
  const auto f = r.failures();
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "1 shut-off");
  EXPECT_EQ(f[1], "2 section fail-safes");
  EXPECT_EQ(f[2], "amplifier/0 grew 1100 kB after the first minute (20000 -> 21100 kB)");
  EXPECT_EQ(f[3], "sim was gone at the end");
  EXPECT_FALSE(r.to_json()["passed"].get<bool>());
}

// The witness's figures are printed beside the loops', so that a stall of every loop at one instant is told apart
// from the stack's own; with no witness (no wake-ups) there is no such line.
TEST(SoakReport, SaysHowLateTheHostsOwnWitnessWoke) {
  auto r = quiet();
  EXPECT_EQ(r.to_text().find("the host itself"), std::string::npos);
  r.host = {"SCHED_FIFO 90 on CPU 0, beside no loop", 3'600'000, 24.1, 1'797'320'384'622'000'000, 7, {}};
  const std::string t = r.to_text();
  EXPECT_NE(t.find("witness thread (SCHED_FIFO 90 on CPU 0, beside no loop) woke at most 24.1 ms late"),
            std::string::npos) << t;
  EXPECT_NE(t.find("7 times 5 ms or more in 3600000 wake-ups"), std::string::npos) << t;
  EXPECT_DOUBLE_EQ(r.to_json()["host"]["max_late_ms"].get<double>(), 24.1);
  EXPECT_TRUE(r.failures().empty()) << "the host's stall alone fails nothing";
}

// A shut-off raised just after the host itself stalled says so, with the stall's length; one far from any stall
// does not. The stalls of 10 ms or more are listed.
TEST(SoakReport, TiesAShutOffToTheHostStallJustBeforeIt) {
  auto r = quiet();
  const int64_t t0 = 1'797'320'384'000'000'000;
  r.host = {"SCHED_FIFO 90 on CPU 0", 100'000, 31.5, t0, 3, {{t0 - 5'000'000'000, 6.0}, {t0, 31.5}, {t0 + 2'000'000, 7.0}}};
  r.shutoffs = 2;
  r.events.push_back({t0 + 20'000'000, "controller/0: pose not updated for 5 frames (20)"});
  r.events.push_back({t0 + 3'000'000'000, "controller/0: pose not updated for 5 frames (5)"});
  ASSERT_NE(r.host_stall_near(t0 + 20'000'000), nullptr);
  EXPECT_DOUBLE_EQ(r.host_stall_near(t0 + 20'000'000)->late_ms, 31.5);
  EXPECT_EQ(r.host_stall_near(t0 + 3'000'000'000), nullptr);
  EXPECT_EQ(r.host_stall_near(t0 - 4'950'000'000)->late_ms, 6.0) << "a stall 50 ms before counts";
  const std::string t = r.to_text();
  EXPECT_NE(t.find("(20) [the host itself stalled 31.5 ms at"), std::string::npos) << t;
  EXPECT_NE(t.find("(5)\n"), std::string::npos) << t;
  EXPECT_NE(t.find("its stalls of 10 ms or more: "), std::string::npos) << t;
  EXPECT_EQ(t.find("7.0 ms,"), std::string::npos) << "a 7 ms stall is not listed: " << t;
  const auto j = r.to_json();
  EXPECT_DOUBLE_EQ(j["events"][0]["host_stall"]["late_ms"].get<double>(), 31.5);
  EXPECT_FALSE(j["events"][1].contains("host_stall"));
  EXPECT_EQ(j["host"]["stalls"].size(), 3u);
}

// A pose gap is the stack's less the time the host held the real-time core in it: a 5.1 ms gap with 3.3 ms of it
// held is 1.8 ms of the stack's; a 4.2 ms gap with no stall near is all the stack's, over the limit.
TEST(SoakReport, APoseGapLessTheTimeTheHostHeldTheCoreIsTheStacks) {
  auto r = quiet();
  const int64_t t0 = 1'797'320'384'000'000'000;
  r.core_witness = "a witness thread SCHED_FIFO 99 on CPU 1, above the loops";
  r.pose_gaps = {{t0, 5.1}, {t0 + 30'000'000'000, 2.9 + 0.4}};
  r.core_stalls = {{1, t0 - 1'200'000, 3.3}, {1, t0 + 10'000'000'000, 20.0}};  // the second falls in no gap
  EXPECT_NEAR(r.host_share_ms(r.pose_gaps[0]), 3.3, 1e-6);
  EXPECT_NEAR(r.host_share_ms(r.pose_gaps[1]), 0, 1e-9);
  EXPECT_NEAR(r.longest_pose_gap_of_the_stack_ms(), 3.3, 1e-6);  // the second, all the stack's
  std::string t = r.to_text();
  EXPECT_NE(t.find("above the loops: held from every thread of the stack (by the host or the kernel) 2 times 0.5 ms "
                   "or more, at most 20.0 ms"),
            std::string::npos) << t;
  EXPECT_NE(t.find("pose gaps over 3 ms (each second's longest): 2; less the time the host held the real-time core "
                   "in them, the longest is 3.3 ms (over the limit: the stack's own)"), std::string::npos) << t;
  EXPECT_NE(t.find("5.1 ms, the host's share 3.3 ms"), std::string::npos) << t;
  r.pose_gaps.pop_back();
  EXPECT_NEAR(r.longest_pose_gap_of_the_stack_ms(), 1.8, 1e-6);
  t = r.to_text();
  EXPECT_EQ(t.find("over the limit"), std::string::npos) << t;
  const auto j = r.to_json();
  EXPECT_NEAR(j["pose_gaps"][0]["host_share_ms"].get<double>(), 3.3, 1e-6);
  EXPECT_EQ(j["core_stalls"].size(), 2u);
  EXPECT_TRUE(r.failures().empty()) << "a pose gap is reported, not failed";
}

// A stall that only touches a gap's edge gives it only what overlaps (1 ms of slack on either side).
TEST(SoakReport, OnlyTheOverlapOfAStallCountsToAGap) {
  auto r = quiet();
  const int64_t t0 = 1'797'320'384'000'000'000;
  r.pose_gaps = {{t0, 4.0}};                       // from t0 - 4 ms to t0
  r.core_stalls = {{1, t0 - 4'500'000, 2.0}};      // from t0 - 6.5 ms to t0 - 4.5 ms: 0.5 ms within the slack
  EXPECT_NEAR(r.host_share_ms(r.pose_gaps[0]), 0.5, 1e-6);
}

// Both loops' cores of a two-core floor held by the same hold count once: the share is the time any core was held.
TEST(SoakReport, TwoCoresHeldAtOnceAreOneHold) {
  auto r = quiet();
  const int64_t t0 = 1'797'320'384'000'000'000;
  r.pose_gaps = {{t0, 6.0}};                                       // from t0 - 6 ms to t0
  r.core_stalls = {{0, t0 - 1'000'000, 3.0}, {1, t0 - 500'000, 3.0}, {1, t0 - 4'500'000, 1.0}};
  EXPECT_NEAR(r.host_share_ms(r.pose_gaps[0]), 4.5, 1e-6);         // t0-5.5..t0-4.5 and t0-4..t0-0.5
}

}  // namespace
}  // namespace mf::diagnostics
