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
  r.host = {"SCHED_FIFO 90 on CPU 0", 3'600'000, 24.1, 1'797'320'384'622'000'000, 7};
  const std::string t = r.to_text();
  EXPECT_NE(t.find("witness thread (SCHED_FIFO 90 on CPU 0, beside no loop) woke at most 24.1 ms late"),
            std::string::npos) << t;
  EXPECT_NE(t.find("7 times 5 ms or more in 3600000 wake-ups"), std::string::npos) << t;
  EXPECT_DOUBLE_EQ(r.to_json()["host"]["max_late_ms"].get<double>(), 24.1);
  EXPECT_TRUE(r.failures().empty()) << "the host's stall alone fails nothing";
}

}  // namespace
}  // namespace mf::diagnostics
