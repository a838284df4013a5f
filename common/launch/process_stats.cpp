#include "common/launch/process_stats.hpp"

#include <dirent.h>
#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace mf::launch {

std::optional<ProcessSample> sample_process(pid_t pid) {
  const std::string base = "/proc/" + std::to_string(pid);
  DIR* dir = opendir((base + "/task").c_str());
  if (!dir) return std::nullopt;
  ProcessSample s;
  while (dirent* e = readdir(dir)) {
    const long tid = std::strtol(e->d_name, nullptr, 10);
    if (tid <= 0) continue;
    std::ifstream in(base + "/task/" + e->d_name + "/schedstat");
    int64_t run_ns = 0;
    if (!(in >> run_ns)) continue;
    const int policy = sched_getscheduler(static_cast<pid_t>(tid));
    ++s.threads;
    if (policy == SCHED_IDLE) continue;  // the keep-awake spinner runs only when its core has nothing else to do
    s.cpu_ns += run_ns;
    if (policy == SCHED_FIFO || policy == SCHED_RR) s.realtime_cpu_ns += run_ns;
  }
  closedir(dir);
  std::ifstream statm(base + "/statm");
  long pages = 0, resident = 0;
  if (statm >> pages >> resident) s.rss_kb = resident * (sysconf(_SC_PAGESIZE) / 1024);
  return s;
}

}  // namespace mf::launch
