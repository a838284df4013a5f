#include "common/launch/stale_shm.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <set>

#include "common/launch/shm_ports.hpp"

namespace mf::launch {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// True if no live process holds the lock file (an exclusive lock can be taken at once).
bool abandoned(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  if (free) ::flock(fd, LOCK_UN);
  ::close(fd);
  return free;
}

// Made (or last changed) at least kStaleAfterSeconds ago.
bool old_enough(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  return ::time(nullptr) - st.st_mtime >= kStaleAfterSeconds;
}

void remove_file(const std::string& dir, const std::string& name, ShmCleanReport& report) {
  if (::unlink((dir + "/" + name).c_str()) == 0) report.removed.push_back(name);
}

}  // namespace

bool remove_shared_memory_port(const std::string& dir, uint64_t port, ShmCleanReport& report) {
  const std::string base = "fastrtps_port" + std::to_string(port);
  const size_t before = report.removed.size();
  for (const std::string& name : {base, base + "_el", base + "_sl", "sem." + base + "_mutex"}) remove_file(dir, name, report);
  return report.removed.size() > before;
}

ShmCleanReport clean_stale_shared_memory(const std::string& dir) {
  ShmCleanReport report;
  std::vector<std::string> locks;
  std::set<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      names.insert(name);
      if (name.rfind("fastrtps_", 0) == 0 && (ends_with(name, "_el") || ends_with(name, "_sl"))) locks.push_back(name);
    }
    closedir(d);
  }
  // A port of MagFloor's numbering that no listener holds any more (its lock went with it) belongs to a process that
  // is gone when that pid is.
  for (const std::string& name : names) {
    if (name.rfind("fastrtps_port", 0) != 0 || name.find('_', 13) != std::string::npos) continue;
    if (names.count(name + "_el") || names.count(name + "_sl")) continue;
    const uint64_t port = std::strtoull(name.c_str() + 13, nullptr, 10);
    const auto owner = shm_port_owner(port);
    if (!owner || ::kill(*owner, 0) == 0 || errno != ESRCH) continue;
    remove_shared_memory_port(dir, port, report);
    ++report.ports_removed;
  }
  for (const std::string& lock : locks) {
    if (!old_enough(dir + "/" + lock)) {
      ++report.too_new;
      continue;
    }
    if (!abandoned(dir + "/" + lock)) {
      ++report.in_use;
      continue;
    }
    const std::string base = lock.substr(0, lock.size() - 3);  // fastrtps_<segment> or fastrtps_port<N>
    const bool port = base.rfind("fastrtps_port", 0) == 0;
    remove_file(dir, base, report);
    remove_file(dir, lock, report);
    if (port) remove_file(dir, "sem." + base + "_mutex", report);  // the port's named mutex
    ++(port ? report.ports_removed : report.segments_removed);
  }
  return report;
}

}  // namespace mf::launch
