#pragma once
// The kernel's memory-access monitors (DAMON's kdamond threads) run on the real-time cores, not beside them.
//
// Why (measured on this project's 2-core virtual machine, whose host runs one kdamond sampling all of physical
// memory every 500 ms for page-out): each sample keeps kdamond busy some 4 ms on the other core, and for those 4 ms
// every loop and feed on the real-time core ran about ten times slower (a plant step of 60 µs took 400 µs, a
// controller cycle of 50 µs took 480 µs), so the pose stopped for 3-6 ms twice a second. The likely reading is that
// clearing accessed bits across the page tables contends, in the hypervisor, with the page-table switches of the
// real-time core's ~10000 context switches a second. On the real-time core itself kdamond runs only while the loops
// sleep, and the scheduler hands the core back the moment one wakes: prototype64-camera, 2-minute soak, overruns
// 929 -> 144 (fieldbus), 150 -> 12 (controller), 327 -> 2 (fusion).
//
// A kernel thread's affinity is the host's, so this is done only where the process may place real-time threads
// (the same permission), and it is said in the log. A monitor that refuses (a kernel thread bound to its core)
// is left where it is, with the reason.
#include <sys/types.h>

#include <string>
#include <vector>

namespace mf::realtime {

struct MemoryMonitor {
  pid_t pid = 0;
  std::string name;  // "kdamond.0"
};

// The kernel threads under `proc_root` (normally /proc) whose name starts "kdamond": children of kthreadd (PPid 2),
// so that a user process that calls itself so is not one.
std::vector<MemoryMonitor> find_memory_monitors(const std::string& proc_root = "/proc");

struct MonitorPlacement {
  int found = 0;
  int moved = 0;      // newly placed on the cores asked for
  int refused = 0;    // could not be moved (no permission, bound to its core)
  std::string text;   // one line for the log
};

// Every memory monitor onto `cpus`. Empty `cpus`: nothing is done.
MonitorPlacement keep_memory_monitors_on(const std::vector<int>& cpus, const std::string& proc_root = "/proc");

}  // namespace mf::realtime
