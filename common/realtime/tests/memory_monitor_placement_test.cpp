#include "common/realtime/memory_monitor_placement.hpp"
#include "common/realtime/thread_policy.hpp"

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace mf::realtime {
namespace {

namespace fs = std::filesystem;

// A /proc of the test's own: one directory per process with the status lines the finder reads.
class FakeProc {
 public:
  FakeProc() : root_(fs::temp_directory_path() / ("mf_fake_proc_" + std::to_string(getpid()))) {
    fs::remove_all(root_);
    fs::create_directories(root_ / "self");  // not a pid: skipped
  }
  ~FakeProc() { fs::remove_all(root_); }
  void add(pid_t pid, const std::string& name, pid_t parent) {
    fs::create_directories(root_ / std::to_string(pid));
    std::ofstream(root_ / std::to_string(pid) / "status")
        << "Name:\t" << name << "\nUmask:\t0000\nState:\tS (sleeping)\nTgid:\t" << pid << "\nPPid:\t" << parent << "\n";
  }
  std::string root() const { return root_.string(); }

 private:
  fs::path root_;
};

TEST(MemoryMonitorPlacement, FindsOnlyKernelThreadsNamedKdamond) {
  FakeProc proc;
  proc.add(349, "kdamond.0", 2);
  proc.add(350, "kdamond.1", 2);
  proc.add(351, "kdamond.0", 1000);  // a user process that calls itself so
  proc.add(352, "kcompactd0", 2);
  fs::create_directories(proc.root() + "/353");  // gone before its status was read
  const auto found = find_memory_monitors(proc.root());
  ASSERT_EQ(found.size(), 2u);
  for (const auto& m : found) {
    EXPECT_TRUE(m.pid == 349 || m.pid == 350) << m.pid;
    EXPECT_EQ(m.name.rfind("kdamond.", 0), 0u) << m.name;
  }
}

TEST(MemoryMonitorPlacement, NoMonitorAndNoCoresLeaveEverythingAlone) {
  FakeProc proc;
  const auto none = keep_memory_monitors_on({0}, proc.root());
  EXPECT_EQ(none.found, 0);
  EXPECT_NE(none.text.find("no kdamond"), std::string::npos) << none.text;
  proc.add(349, "kdamond.0", 2);
  const auto no_cores = keep_memory_monitors_on({}, proc.root());
  EXPECT_EQ(no_cores.found, 1);
  EXPECT_EQ(no_cores.moved, 0);
  EXPECT_NE(no_cores.text.find("left where they are"), std::string::npos) << no_cores.text;
}

// A real process stands in for the kernel thread: the fake /proc says it is one, the move is the kernel's.
TEST(MemoryMonitorPlacement, MovesAMonitorOnceAndSaysWhatItCouldNotMove) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    pause();
    _exit(0);
  }
  FakeProc proc;
  proc.add(child, "kdamond.0", 2);
  const int cpu = affinity_of(0).back();
  const auto first = keep_memory_monitors_on({cpu}, proc.root());
  EXPECT_EQ(first.found, 1);
  EXPECT_EQ(first.moved, 1) << first.text;
  EXPECT_EQ(affinity_of(child), std::vector<int>{cpu});
  EXPECT_NE(first.text.find("on CPU " + std::to_string(cpu)), std::string::npos) << first.text;
  const auto again = keep_memory_monitors_on({cpu}, proc.root());
  EXPECT_EQ(again.moved, 0) << "already there: " << again.text;
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);

  proc.add(child, "kdamond.0", 2);  // the same entry, the process now gone
  const auto gone = keep_memory_monitors_on({cpu}, proc.root());
  EXPECT_EQ(gone.refused, 1);
  EXPECT_NE(gone.text.find("not moved: kdamond.0 (No such process)"), std::string::npos) << gone.text;
}

}  // namespace
}  // namespace mf::realtime
