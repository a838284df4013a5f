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
  int too_new = 0;                    // lock files made less than kStaleAfterSeconds ago, left alone
  std::vector<std::string> removed;   // file names
};

// A lock file younger than this is left alone, held or not. Fast DDS makes a lock file (open with O_CREAT) and then
// takes it (flock): a cleaner that looks in between finds it free, and removing it, or the segment made right
// after it, unlinks a live participant's memory. Its peers then cannot open the segment, and Fast DDS 2.9's
// listener spins on the first message from it (common/realtime/spin_watch.hpp): a test that made its participant
// while the launcher cleaned at start lost the whole stack so (CI at b7a3b2d). A leftover of a process that died
// within this time of making it waits for the next clean.
inline constexpr int kStaleAfterSeconds = 10;

// Cleans `dir` (/dev/shm by default). Files of live owners are never touched, nor anything made in the last
// kStaleAfterSeconds.
ShmCleanReport clean_stale_shared_memory(const std::string& dir = "/dev/shm");

// Removes shared-memory port `port`'s files from `dir`: fastrtps_port<N>, its lock files (_el, _sl) and its mutex
// (sem.fastrtps_port<N>_mutex); the names of those it removed go into `report`. Returns whether the port was there.
bool remove_shared_memory_port(const std::string& dir, uint64_t port, ShmCleanReport& report);

}  // namespace mf::launch
