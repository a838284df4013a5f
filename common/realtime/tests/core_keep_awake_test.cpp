#include "common/realtime/core_keep_awake.hpp"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <stdlib.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

// The lock files in a directory of this test's own, not a running stack's /dev/shm.
class CoreKeepAwakeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/mf_keep_awake_XXXXXX";
    dir_ = mkdtemp(tmpl);
    setenv("MAGFLOOR_KEEP_AWAKE_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    unsetenv("MAGFLOOR_KEEP_AWAKE_DIR");
    std::filesystem::remove_all(dir_);
  }
  std::string dir_;
};

// The id of this process's thread named mf-keepawake, if there is one.
std::optional<pid_t> spinner_tid() {
  for (pid_t tid : own_thread_ids()) {
    std::ifstream comm("/proc/self/task/" + std::to_string(tid) + "/comm");
    std::string name;
    if (std::getline(comm, name) && name == "mf-keepawake") return tid;
  }
  return std::nullopt;
}

std::optional<pid_t> wait_for_spinner() {
  for (int i = 0; i < 200; ++i) {
    if (auto t = spinner_tid(); t && sched_getscheduler(*t) == SCHED_IDLE) return t;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

TEST_F(CoreKeepAwakeTest, OneSpinnerPerCoreAtIdlePriorityOnThatCoreOnly) {
  const int cpu = ThreadPolicy::instance().all_cpus().back();
  CoreKeepAwake keep;
  EXPECT_EQ(keep.poll({cpu}), std::vector<int>{cpu});
  EXPECT_EQ(keep.poll({cpu}), std::vector<int>{});  // already spinning: not a second one
  const auto tid = wait_for_spinner();
  ASSERT_TRUE(tid.has_value()) << "no SCHED_IDLE thread named mf-keepawake";
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(*tid, sizeof(set), &set), 0);
  EXPECT_EQ(CPU_COUNT(&set), 1);
  EXPECT_TRUE(CPU_ISSET(cpu, &set));
  EXPECT_NE(ThreadPolicy::instance().table().find("keep-awake"), std::string::npos);
}

// A service settles its unplaced threads as helpers (nice -10, every core) while the spinner may just be starting:
// whatever the order, the spinner ends at idle priority on its core, never a busy loop at a helper's priority.
TEST_F(CoreKeepAwakeTest, SettlingTheProcesssThreadsNeverMakesTheSpinnerAHelper) {
  const int cpu = ThreadPolicy::instance().all_cpus().back();
  for (int round = 0; round < 40; ++round) {
    CoreKeepAwake keep;
    ASSERT_EQ(keep.poll({cpu}), std::vector<int>{cpu});
    for (int i = 0; i < 3; ++i) ThreadPolicy::instance().settle_unplaced();
    const auto tid = wait_for_spinner();
    ASSERT_TRUE(tid.has_value()) << "round " << round;
    ThreadPolicy::instance().settle_unplaced();
    EXPECT_EQ(sched_getscheduler(*tid), SCHED_IDLE) << "round " << round;
    cpu_set_t set;
    CPU_ZERO(&set);
    ASSERT_EQ(sched_getaffinity(*tid, sizeof(set), &set), 0);
    EXPECT_EQ(CPU_COUNT(&set), 1) << "round " << round;
  }
}

// Another holder of the core's lock (another process on the host) keeps it; when it goes, the next poll takes over.
TEST_F(CoreKeepAwakeTest, TheCoreGoesToWhoeverPollsAfterItsHolderLeaves) {
  const int cpu = ThreadPolicy::instance().all_cpus().front();
  auto first = std::make_unique<CoreKeepAwake>();
  ASSERT_EQ(first->poll({cpu}), std::vector<int>{cpu});
  CoreKeepAwake second;
  EXPECT_EQ(second.poll({cpu}), std::vector<int>{});
  EXPECT_TRUE(second.held().empty());
  first.reset();
  EXPECT_FALSE(spinner_tid().has_value()) << "the spinner outlived its owner";
  EXPECT_EQ(second.poll({cpu}), std::vector<int>{cpu});
  EXPECT_EQ(second.held(), std::vector<int>{cpu});
}

TEST(CoreKeepAwake, OffWhenTheEnvironmentSaysSo) {
  setenv("MAGFLOOR_KEEP_AWAKE", "off", 1);
  EXPECT_FALSE(CoreKeepAwake::enabled_by_environment());
  unsetenv("MAGFLOOR_KEEP_AWAKE");
  EXPECT_TRUE(CoreKeepAwake::enabled_by_environment());
}

TEST(SpinShare, KeepsSpinningOnACoreTheLoopsLeaveMostlyIdle) {
  SpinShare share(0, 0);
  for (int64_t ms = 1; ms <= 1000; ++ms) EXPECT_EQ(share.update(ms * 1'000'000, ms * 700'000), SpinShare::Verdict::kSpin);
  EXPECT_EQ(share.steps_aside(), 0u);
}

TEST(SpinShare, StepsAsideWhenTheLoopsLeaveItLessThanTheFairServersShare) {
  SpinShare share(0, 0);
  EXPECT_EQ(share.update(400'000'000, 2'000'000), SpinShare::Verdict::kSpin);  // the window is not yet full
  EXPECT_EQ(share.update(500'000'000, 20'000'000), SpinShare::Verdict::kStepAside);  // 4 %
  EXPECT_EQ(share.update(1'000'000'000, 50'000'000), SpinShare::Verdict::kSpin);   // 6 % of the next window
  EXPECT_EQ(share.steps_aside(), 1u);
}

TEST(SpinShare, ItsOwnSleepIsNoStarvation) {
  SpinShare share(0, 0);
  ASSERT_EQ(share.update(500'000'000, 1'000'000), SpinShare::Verdict::kStepAside);
  share.restart(1'500'000'000, 1'000'000);  // back after one server period asleep, then spinning freely
  EXPECT_EQ(share.update(2'000'000'000, 400'000'000), SpinShare::Verdict::kSpin);
  EXPECT_EQ(share.steps_aside(), 1u);
}

TEST(SpinShare, StepsAsideAtOnceAfterALongStarvation) {
  // Not run for 900 ms (the fair server is what runs it now): the first look says so.
  SpinShare share(0, 0);
  EXPECT_EQ(share.update(900'000'000, 1'000'000), SpinShare::Verdict::kStepAside);
}

}  // namespace
}  // namespace mf::realtime

namespace mf::realtime {
namespace {

TEST(CoresToKeepAwake, AllTheRealtimeCoresUnlessTheyAreEveryCpuOfTheHost) {
  EXPECT_EQ(cores_to_keep_awake({1}, 2), (std::vector<int>{1}));        // the prototype on this 2-core host
  EXPECT_EQ(cores_to_keep_awake({2, 3}, 4), (std::vector<int>{2, 3}));
  EXPECT_TRUE(cores_to_keep_awake({0, 1}, 2).empty());                   // the MagFloor on this 2-core host
  EXPECT_TRUE(cores_to_keep_awake({0}, 1).empty());
  EXPECT_TRUE(cores_to_keep_awake({}, 2).empty());
}

}  // namespace
}  // namespace mf::realtime
