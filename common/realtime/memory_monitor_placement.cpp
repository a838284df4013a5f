#include "common/realtime/memory_monitor_placement.hpp"

#include <dirent.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

constexpr pid_t kKthreadd = 2;  // the parent of every kernel thread

// Name and parent from /proc/PID/status; false if it is gone or unreadable.
bool read_status(const std::string& path, std::string& name, pid_t& parent) {
  std::ifstream in(path);
  if (!in) return false;
  bool have_name = false, have_parent = false;
  for (std::string line; std::getline(in, line) && !(have_name && have_parent);) {
    if (line.rfind("Name:", 0) == 0) {
      name = line.substr(line.find_first_not_of(" \t", 5));
      have_name = true;
    } else if (line.rfind("PPid:", 0) == 0) {
      parent = static_cast<pid_t>(std::strtol(line.c_str() + 5, nullptr, 10));
      have_parent = true;
    }
  }
  return have_name && have_parent;
}

}  // namespace

std::vector<MemoryMonitor> find_memory_monitors(const std::string& proc_root) {
  std::vector<MemoryMonitor> found;
  DIR* dir = opendir(proc_root.c_str());
  if (!dir) return found;
  while (dirent* e = readdir(dir)) {
    const long pid = std::strtol(e->d_name, nullptr, 10);
    if (pid <= 0) continue;
    std::string name;
    pid_t parent = 0;
    if (!read_status(proc_root + "/" + e->d_name + "/status", name, parent)) continue;
    if (parent == kKthreadd && name.rfind("kdamond", 0) == 0) found.push_back({static_cast<pid_t>(pid), name});
  }
  closedir(dir);
  return found;
}

MonitorPlacement keep_memory_monitors_on(const std::vector<int>& cpus, const std::string& proc_root) {
  MonitorPlacement out;
  const auto monitors = find_memory_monitors(proc_root);
  out.found = static_cast<int>(monitors.size());
  if (cpus.empty() || monitors.empty()) {
    out.text = monitors.empty() ? "memory monitors: no kdamond runs" : "memory monitors: left where they are";
    return out;
  }
  std::string refused;
  for (const auto& m : monitors) {
    if (affinity_of(m.pid) == cpus) continue;
    if (set_affinity(m.pid, cpus)) {
      ++out.moved;
    } else {
      ++out.refused;
      refused += " " + m.name + " (" + std::strerror(errno) + ")";
    }
  }
  out.text = "memory monitors: " + std::to_string(out.found) + " kdamond, on CPU " + cpu_list_text(cpus) +
             " with the loops (they slow a real-time core from beside it; memory_monitor_placement.hpp)";
  if (out.moved) out.text += ", " + std::to_string(out.moved) + " moved there now";
  if (out.refused) out.text += "; not moved:" + refused;
  return out;
}

}  // namespace mf::realtime
