// §3.4.1's automated test against the simulated drives, healthy and with each injectable fault.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/drive/self_test.hpp"
#include "common/drive/sim_backend.hpp"

namespace mf::drive {
namespace {

struct TestRun {
  std::vector<DriveVerdict> verdicts;
  int cycles = 0;
};

TestRun run(SimSectionBackend& backend) {
  SelfTest test;
  test.start(backend.drive_count(), {});
  std::vector<DriveCommand> cmd(backend.drive_count());
  std::vector<DriveFeedback> fb(backend.drive_count());
  TestRun r;
  for (; r.cycles < 20000; ++r.cycles) {
    backend.cycle(cmd.data(), fb.data());
    if (!test.step(fb.data(), cmd.data())) break;
  }
  for (int d = 0; d < backend.drive_count(); ++d) r.verdicts.push_back(test.verdict(d));
  return r;
}

TEST(SelfTest, HealthyDrivesPassInUnderASecond) {
  SimBackendParams p;
  p.drives = 32;  // the prototype's 64 coils
  SimSectionBackend b(p);
  const TestRun r = run(b);
  for (int d = 0; d < 32; ++d) EXPECT_TRUE(r.verdicts[d].passed) << d << ": " << r.verdicts[d].reason;
  EXPECT_LT(r.cycles * 0.0005, 1.0);
  EXPECT_GT(r.cycles * 0.0005, 4 * (0.05 + 0.01 + 0.05));  // four ramped checks per drive
}

TEST(SelfTest, EveryInjectedFaultIsFoundAndNamed) {
  SimBackendParams p;
  p.drives = 6;
  SimSectionBackend b(p);
  b.inject(1, InjectedFault::kOpenOutput2);
  b.inject(2, InjectedFault::kSwappedOutputs);
  b.inject(3, InjectedFault::kNeverEnables);
  b.inject(4, InjectedFault::kLostCommunication);
  const TestRun r = run(b);
  EXPECT_TRUE(r.verdicts[0].passed);
  EXPECT_TRUE(r.verdicts[5].passed);
  EXPECT_EQ(std::string(r.verdicts[1].reason), "output 2 open: 0.00 A of +1.00 A");
  EXPECT_EQ(std::string(r.verdicts[2].reason), "outputs swapped: output 1's target flowed in output 2 (1.00 A)");
  EXPECT_EQ(std::string(r.verdicts[3].reason), "never enabled (stuck in switch on disabled)");
  EXPECT_EQ(std::string(r.verdicts[4].reason), "no communication with the drive");
  for (int d = 1; d <= 4; ++d) EXPECT_FALSE(r.verdicts[d].passed);
}

}  // namespace
}  // namespace mf::drive
