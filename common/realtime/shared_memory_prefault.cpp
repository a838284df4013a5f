#include "common/realtime/shared_memory_prefault.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#ifndef MADV_POPULATE_READ
#define MADV_POPULATE_READ 22  // Linux 5.14
#endif

namespace mf::realtime {
namespace {

constexpr uintptr_t kStepBytes = 64 * 1024;

}  // namespace

PrefaultResult SharedMemoryPrefault::run() {
  PrefaultResult r;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  std::set<std::string> present;
  while (std::getline(maps, line)) {
    // "start-end perms offset dev inode path"
    std::istringstream fields(line);
    std::string range, perms, offset, dev, inode, path;
    if (!(fields >> range >> perms >> offset >> dev >> inode >> path)) continue;
    if (path.compare(0, prefix_.size(), prefix_) != 0 || perms[0] != 'r') continue;
    const std::string key = range + " " + path;
    present.insert(key);
    if (seen_.count(key)) continue;
    uintptr_t start = 0, end = 0;
    if (std::sscanf(range.c_str(), "%" SCNxPTR "-%" SCNxPTR, &start, &end) != 2 || end <= start) continue;
    seen_.insert(key);
    // In 64 kB steps, a short hold of the mmap lock each: while one call holds it a receive thread's mmap of a new
    // peer's segment waits, and behind that every page fault of the loops (a whole 4 MB at once held a loop 26 ms).
    bool ok = true;
    for (uintptr_t at = start; at < end && ok; at += kStepBytes) {
      ok = madvise(reinterpret_cast<void*>(at), std::min<uintptr_t>(kStepBytes, end - at), MADV_POPULATE_READ) == 0;
      sched_yield();
    }
    if (!ok) {
      ++r.failed;
      continue;
    }
    ++r.mappings;
    r.bytes += static_cast<int64_t>(end - start);
  }
  // A segment unmapped since (its peer left) is forgotten: another may be mapped at the same address later.
  for (auto it = seen_.begin(); it != seen_.end();) it = present.count(*it) ? std::next(it) : seen_.erase(it);
  return r;
}

}  // namespace mf::realtime
