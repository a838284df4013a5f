#pragma once
// Fast DDS's shared-memory files of processes that are gone (/dev/shm/fastrtps_*), removed at start so that a
// crash leaves nothing behind for the next stack (DESIGN.md, Fast DDS notes). Each segment and port has a lock file
// ("_el" exclusive, "_sl" shared) that its live owners hold with flock(): a lock nobody holds marks a zombie. Unlike
// fastdds-tools' `fastdds shm clean`, ports of any number are cleaned (the services' stream ports lie above 65535).
#include <cstdint>
#include <string>
#include <vector>

namespace mf::launch {

struct ShmCleanReport {
  int segments_removed = 0;
  int ports_removed = 0;
  int in_use = 0;                     // lock files a live process holds
  std::vector<std::string> removed;   // file names
};

// Cleans `dir` (/dev/shm by default). Files of live owners are never touched. Not to be run while another process
// of this host is creating its participant (its lock may not be taken yet): the launcher runs it before starting.
ShmCleanReport clean_stale_shared_memory(const std::string& dir = "/dev/shm");

// Removes shared-memory port `port`'s files from `dir`: fastrtps_port<N>, its lock files (_el, _sl) and its mutex
// (sem.fastrtps_port<N>_mutex); the names of those it removed go into `report`. Returns whether the port was there.
bool remove_shared_memory_port(const std::string& dir, uint64_t port, ShmCleanReport& report);

}  // namespace mf::launch
