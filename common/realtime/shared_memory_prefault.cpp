#include "common/realtime/shared_memory_prefault.hpp"

#include <sys/mman.h>

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#ifndef MADV_POPULATE_READ
#define MADV_POPULATE_READ 22  // Linux 5.14
#endif

namespace mf::realtime {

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
    if (madvise(reinterpret_cast<void*>(start), end - start, MADV_POPULATE_READ) != 0) {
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
