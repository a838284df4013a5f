#include "common/realtime/shared_memory_prefault.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <string>

namespace mf::realtime {
namespace {

// This process's resident kB of the mapping at `p`, from /proc/self/smaps (mincore would tell the page cache's
// residency, which the writer's touches already made).
long mapped_kb(const void* p) {
  char start[32];
  std::snprintf(start, sizeof start, "%lx-", reinterpret_cast<unsigned long>(p));
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool in = false;
  while (std::getline(smaps, line)) {
    if (line.find('-') != std::string::npos && line.find(' ') > line.find('-') && std::isxdigit(line[0]))
      in = line.rfind(start, 0) == 0;
    if (in && line.rfind("Rss:", 0) == 0) return std::stol(line.substr(4));
  }
  return -1;
}

// A segment as a peer's would be mapped: a /dev/shm file, mapped whole, none of it touched. run() faults it all in
// once, and a second run finds nothing new.
TEST(SharedMemoryPrefault, FaultsInANewSegmentOnceAndOnlyThose) {
  const std::string name = "/mf_prefault_test_" + std::to_string(getpid());
  const int fd = shm_open(name.c_str(), O_CREAT | O_RDWR, 0600);
  ASSERT_GE(fd, 0);
  constexpr size_t kBytes = 1 << 20;
  ASSERT_EQ(ftruncate(fd, kBytes), 0);
  // The writer's side touches its pages (they are in the page cache); this process's mapping has none yet.
  void* writer = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ASSERT_NE(writer, MAP_FAILED);
  for (size_t i = 0; i < kBytes; i += 4096) static_cast<char*>(writer)[i] = 1;
  void* reader = mmap(nullptr, kBytes, PROT_READ, MAP_SHARED, fd, 0);
  ASSERT_NE(reader, MAP_FAILED);
  EXPECT_EQ(mapped_kb(reader), 0) << "nothing mapped in before a read";

  SharedMemoryPrefault other("/dev/shm/mf_no_such_prefix_");
  EXPECT_EQ(other.run().mappings, 0);
  SharedMemoryPrefault prefault("/dev/shm" + name);
  const auto first = prefault.run();
  EXPECT_EQ(first.failed, 0);
  EXPECT_EQ(first.mappings, 2) << "the writer's mapping and the reader's";
  EXPECT_EQ(first.bytes, static_cast<int64_t>(2 * kBytes));
  EXPECT_EQ(mapped_kb(reader), static_cast<long>(kBytes / 1024));
  EXPECT_EQ(prefault.run().mappings, 0) << "populated once";

  munmap(reader, kBytes);
  munmap(writer, kBytes);
  close(fd);
  shm_unlink(name.c_str());
}

}  // namespace
}  // namespace mf::realtime
