#include "common/realtime/spin_watch.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>

namespace mf::realtime {

bool read_thread_usage(pid_t tid, ThreadUsage& out) {
  const std::string task = "/proc/self/task/" + std::to_string(tid);
  std::ifstream schedstat(task + "/schedstat");
  long long on_cpu_ns = 0;
  if (!(schedstat >> on_cpu_ns)) return false;
  std::ifstream status(task + "/status");
  std::string line;
  bool found = false;
  while (std::getline(status, line)) {
    if (line.rfind("voluntary_ctxt_switches:", 0) == 0) {
      out.voluntary_switches = std::strtoull(line.c_str() + std::strlen("voluntary_ctxt_switches:"), nullptr, 10);
      found = true;
      break;
    }
  }
  if (!found) return false;
  out.tid = tid;
  out.cpu_ns = on_cpu_ns;
  return true;
}

std::vector<SpinWatch::Spinning> SpinWatch::update(int64_t now_ns, const std::vector<ThreadUsage>& threads) {
  std::vector<Spinning> found;
  if (!due(now_ns)) return found;
  std::vector<Seen> next;
  next.reserve(threads.size());
  for (const ThreadUsage& now : threads) {
    Seen s{now, false};
    for (const Seen& before : seen_) {
      if (before.at_start.tid != now.tid) continue;
      const double share = static_cast<double>(now.cpu_ns - before.at_start.cpu_ns) /
                           static_cast<double>(now_ns - window_start_ns_);
      const uint64_t switches = now.voluntary_switches - before.at_start.voluntary_switches;
      const bool spinning = share >= kMinShare && switches < kMaxSwitches;
      if (spinning && !before.reported) found.push_back({now.tid, share, switches});
      s.reported = spinning;
      break;
    }
    next.push_back(s);
  }
  seen_ = std::move(next);
  window_start_ns_ = now_ns;
  return found;
}

}  // namespace mf::realtime
