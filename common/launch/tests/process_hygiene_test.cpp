#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <signal.h>

#include <cerrno>
#include <ctime>

#include "common/launch/domain_lock.hpp"
#include "common/launch/shm_ports.hpp"
#include "common/launch/stale_shm.hpp"

namespace mf::launch {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  TempDir() : path(fs::temp_directory_path() / ("mf_hygiene_" + std::to_string(getpid()))) { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  void touch(const std::string& name) const { std::ofstream(path / name) << "x"; }
  // As a leftover of a process that died a minute ago.
  void age(const std::string& name) const {
    const timespec old[2] = {{::time(nullptr) - 60, 0}, {::time(nullptr) - 60, 0}};
    ::utimensat(AT_FDCWD, (path / name).c_str(), old, 0);
  }
  bool has(const std::string& name) const { return fs::exists(path / name); }
  fs::path path;
};

TEST(StaleSharedMemory, RemovesWhatNoLiveProcessHoldsAndKeepsTheRest) {
  TempDir dir;
  // A live port (its lock held, as Fast DDS holds it), a dead port above 65535 and a dead segment.
  for (const char* f : {"fastrtps_port7411", "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex",
                        "fastrtps_port1073750000", "fastrtps_port1073750000_el", "sem.fastrtps_port1073750000_mutex",
                        "fastrtps_0123456789abcdef", "fastrtps_0123456789abcdef_el", "unrelated_el"}) {
    dir.touch(f);
    dir.age(f);
  }
  const int held = ::open((dir.path / "fastrtps_port7411_el").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_SH), 0);
  const auto report = clean_stale_shared_memory(dir.path.string());
  EXPECT_EQ(report.ports_removed, 1);
  EXPECT_EQ(report.segments_removed, 1);
  EXPECT_EQ(report.in_use, 1);
  EXPECT_TRUE(dir.has("fastrtps_port7411"));
  EXPECT_TRUE(dir.has("sem.fastrtps_port7411_mutex"));
  EXPECT_FALSE(dir.has("fastrtps_port1073750000"));
  EXPECT_FALSE(dir.has("fastrtps_port1073750000_el"));
  EXPECT_FALSE(dir.has("sem.fastrtps_port1073750000_mutex"));
  EXPECT_FALSE(dir.has("fastrtps_0123456789abcdef"));
  EXPECT_TRUE(dir.has("unrelated_el"));
  ::close(held);
}

// A lock nobody holds yet may be a participant's being made (Fast DDS makes the file, then takes it): left alone
// until it is kStaleAfterSeconds old.
TEST(StaleSharedMemory, KeepsAFreeLockMadeJustNowAndItsSegment) {
  TempDir dir;
  for (const char* f : {"fastrtps_fedcba9876543210", "fastrtps_fedcba9876543210_el"}) dir.touch(f);
  const auto report = clean_stale_shared_memory(dir.path.string());
  EXPECT_EQ(report.segments_removed, 0);
  EXPECT_EQ(report.too_new, 1);
  EXPECT_TRUE(dir.has("fastrtps_fedcba9876543210"));
  EXPECT_TRUE(dir.has("fastrtps_fedcba9876543210_el"));
  dir.age("fastrtps_fedcba9876543210_el");
  EXPECT_EQ(clean_stale_shared_memory(dir.path.string()).segments_removed, 1);
  EXPECT_FALSE(dir.has("fastrtps_fedcba9876543210"));
}

// A port of MagFloor's numbering (common/launch/shm_ports.hpp) left without its lock file: removed when its
// process is gone, kept while it lives.
TEST(StaleSharedMemory, RemovesOrphanedPortsOfDeadProcessesOnly) {
  TempDir dir;
  const uint32_t mine = shm_port_block(getpid(), 0) + kStreamPort;
  pid_t dead = 0;
  for (pid_t p = 30000; p > 2; --p)
    if (::kill(p, 0) != 0 && errno == ESRCH) {
      dead = p;
      break;
    }
  ASSERT_GT(dead, 0);
  const uint32_t theirs = shm_port_block(dead, 1) + kUserPort;
  EXPECT_EQ(shm_port_owner(theirs), dead);
  for (const std::string& f : {"fastrtps_port" + std::to_string(mine), "fastrtps_port" + std::to_string(theirs),
                              "sem.fastrtps_port" + std::to_string(theirs) + "_mutex", std::string("fastrtps_port7411")})
    dir.touch(f);
  const auto report = clean_stale_shared_memory(dir.path.string());
  EXPECT_EQ(report.ports_removed, 1);
  EXPECT_TRUE(dir.has("fastrtps_port" + std::to_string(mine)));
  EXPECT_FALSE(dir.has("fastrtps_port" + std::to_string(theirs)));
  EXPECT_FALSE(dir.has("sem.fastrtps_port" + std::to_string(theirs) + "_mutex"));
  EXPECT_TRUE(dir.has("fastrtps_port7411"));  // Fast DDS's own numbering, no lock: not ours to judge
}

TEST(DomainLock, ASecondLauncherOnTheDomainIsRefusedAndLearnsWhoRunsIt) {
  TempDir dir;
  auto first = DomainLock::acquire(7, {1234, "prototype64-camera", "/etc/x.textproto"}, dir.path.string());
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(DomainLock::acquire(7, {99, "magfloor-camera", ""}, dir.path.string()).has_value());
  const auto owner = DomainLock::owner(7, dir.path.string());
  ASSERT_TRUE(owner.has_value());
  EXPECT_EQ(owner->pid, 1234);
  EXPECT_EQ(owner->installation, "prototype64-camera");
  EXPECT_TRUE(DomainLock::acquire(8, {99, "magfloor-camera", ""}, dir.path.string()).has_value());  // another domain
  first.reset();  // the first launcher ends: the domain is free again
  EXPECT_TRUE(DomainLock::acquire(7, {99, "magfloor-camera", ""}, dir.path.string()).has_value());
}

}  // namespace
}  // namespace mf::launch
