#pragma once
// Faults in, whole, each shared-memory segment of Fast DDS this process maps. Fast DDS's SHM transport maps a peer's
// segment (4 MB, deploy/qos) when its first buffer arrives, and a buffer's pages only as buffers land on them: as a
// peer's allocator wanders over its segment, the reader's resident memory grew by about 30 kB a minute for an hour
// (smaps: all of it in the /dev/shm/fastrtps_* mappings), and with mlockall(MCL_ONFAULT) each of those first touches
// was a page fault on the receive path. Populated once (madvise MADV_POPULATE_READ), a segment costs its size at
// once and then nothing more; a peer that leaves takes its segment with it (Fast DDS's segment watchdog unmaps it).
// Helper threads only: it reads /proc/self/maps.
#include <cstdint>
#include <set>
#include <string>

namespace mf::realtime {

struct PrefaultResult {
  int mappings = 0;    // newly populated this time
  int64_t bytes = 0;
  int failed = 0;      // madvise refused (an old kernel): left to fault in as before
};

class SharedMemoryPrefault {
 public:
  // Mappings whose path starts with this (Fast DDS's segments; its ports are small and fully used anyway).
  explicit SharedMemoryPrefault(std::string path_prefix = "/dev/shm/fastrtps_") : prefix_(std::move(path_prefix)) {}
  // Populates the mappings not seen before.
  PrefaultResult run();

 private:
  std::string prefix_;
  std::set<std::string> seen_;  // "start-end path" of each mapping populated
};

}  // namespace mf::realtime
