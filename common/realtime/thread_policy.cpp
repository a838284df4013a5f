#include "common/realtime/thread_policy.hpp"

#include <alloca.h>
#include <dirent.h>
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/realtime/flow_priority.hpp"

namespace mf::realtime {
pid_t own_tid() { return static_cast<pid_t>(syscall(SYS_gettid)); }

namespace {

bool realtime_disabled_by_environment() {
  const char* env = std::getenv("MAGFLOOR_REALTIME");
  return env && std::string(env) == "off";
}

}  // namespace

std::vector<pid_t> own_thread_ids() {
  std::vector<pid_t> ids;
  if (DIR* dir = opendir("/proc/self/task")) {
    while (dirent* e = readdir(dir))
      if (const long tid = std::strtol(e->d_name, nullptr, 10); tid > 0) ids.push_back(static_cast<pid_t>(tid));
    closedir(dir);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool set_affinity(pid_t tid, const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  return sched_setaffinity(tid, sizeof(set), &set) == 0;
}

std::vector<int> affinity_of(pid_t tid) {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(tid, sizeof(set), &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

std::string task_file_line(pid_t tid, const std::string& file) {
  std::ifstream in("/proc/self/task/" + std::to_string(tid) + "/" + file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string thread_name(pid_t tid) { return task_file_line(tid, "comm"); }

std::string scheduling_of(pid_t tid) {
  const int policy = sched_getscheduler(tid);
  sched_param p{};
  sched_getparam(tid, &p);
  std::ostringstream out;
  if (policy == SCHED_FIFO) out << "SCHED_FIFO " << p.sched_priority;
  else if (policy == SCHED_RR) out << "SCHED_RR " << p.sched_priority;
  else out << "normal";
  if (policy != SCHED_FIFO && policy != SCHED_RR)
    if (const int nice = getpriority(PRIO_PROCESS, static_cast<id_t>(tid)); nice != 0) out << ", nice " << nice;
  return out.str();
}

const char* thread_class_name(ThreadClass c) {
  switch (c) {
    case ThreadClass::kLoop: return "loop";
    case ThreadClass::kFeed: return "feed";
    case ThreadClass::kTransport: return "transport";
    case ThreadClass::kHelper: return "helper";
    case ThreadClass::kKeepAwake: return "keep-awake";
  }
  return "helper";
}

std::string Placement::text() const {
  std::ostringstream t;
  t << thread_class_name(thread_class) << ", ";
  if (realtime) t << "SCHED_FIFO " << priority;
  else t << "normal scheduling" << (nice != 0 ? ", nice " + std::to_string(nice) : std::string());
  t << " on CPU " << cpus;
  if (!note.empty()) t << " (" << note << ")";
  return t.str();
}

std::vector<int> parse_cpu_list(const std::string& text) {
  std::vector<int> cpus;
  if (text.empty() || text.back() == ',') return {};
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (part.empty()) return {};
    char* end = nullptr;
    const long first = std::strtol(part.c_str(), &end, 10);
    long last = first;
    if (*end == '-') last = std::strtol(end + 1, &end, 10);
    if (*end != '\0' || first < 0 || last < first || last >= CPU_SETSIZE) return {};
    for (long c = first; c <= last; ++c) cpus.push_back(static_cast<int>(c));
  }
  std::sort(cpus.begin(), cpus.end());
  cpus.erase(std::unique(cpus.begin(), cpus.end()), cpus.end());
  return cpus;
}

std::string cpu_list_text(const std::vector<int>& cpus) {
  std::ostringstream out;
  for (size_t i = 0; i < cpus.size();) {
    size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (i > 0) out << ",";
    out << cpus[i];
    if (j > i) out << "-" << cpus[j];
    i = j + 1;
  }
  return out.str();
}

ThreadPolicy& ThreadPolicy::instance() {
  static ThreadPolicy policy;
  return policy;
}

ThreadPolicy::ThreadPolicy() : all_cpus_(affinity_of(0)), loop_priority_(kLowestLoopPriority) {
  if (all_cpus_.empty()) all_cpus_.push_back(0);
  if (const char* env = std::getenv("MAGFLOOR_RT_CPUS"); env && *env) {
    for (int c : parse_cpu_list(env))
      if (std::find(all_cpus_.begin(), all_cpus_.end(), c) != all_cpus_.end()) realtime_cpus_.push_back(c);
  }
  if (realtime_cpus_.empty()) realtime_cpus_.push_back(all_cpus_.back());
  for (int c : all_cpus_)
    if (std::find(realtime_cpus_.begin(), realtime_cpus_.end(), c) == realtime_cpus_.end()) other_cpus_.push_back(c);
  if (other_cpus_.empty()) other_cpus_ = all_cpus_;
}

void ThreadPolicy::set_service(std::string_view service) {
  std::lock_guard lock(mutex_);
  loop_priority_ = loop_priority_of(service);
}

int ThreadPolicy::loop_priority() const {
  std::lock_guard lock(mutex_);
  return loop_priority_;
}

bool ThreadPolicy::realtime_permitted() const {
  if (realtime_disabled_by_environment()) return false;
  rlimit limit{};
  return geteuid() == 0 || (getrlimit(RLIMIT_RTPRIO, &limit) == 0 && limit.rlim_cur > 0);
}

Placement ThreadPolicy::apply(pid_t tid, ThreadClass thread_class) {
  Placement p;
  p.thread_class = thread_class;
  const bool transport = thread_class == ThreadClass::kTransport;
  const bool wants_realtime = thread_class == ThreadClass::kLoop || thread_class == ThreadClass::kFeed || transport;
  if (wants_realtime) {
    sched_param param{};
    param.sched_priority = transport ? kTransportPriority : loop_priority_;
    if (realtime_disabled_by_environment()) {
      p.note = "MAGFLOOR_REALTIME=off";
    } else if (sched_setscheduler(tid, SCHED_FIFO, &param) == 0) {
      p.realtime = true;
      p.priority = param.sched_priority;
    } else {
      p.note = std::string("no real-time permission: ") + std::strerror(errno);
    }
  } else {
    sched_param param{};
    sched_setscheduler(tid, SCHED_OTHER, &param);
    if (!realtime_disabled_by_environment() && setpriority(PRIO_PROCESS, static_cast<id_t>(tid), kHelperNice) == 0)
      p.nice = kHelperNice;
    else
      p.nice = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
  }
  // Loops and feeds on the real-time cores, transport threads off them, helpers anywhere (a thread inherits its
  // creator's affinity).
  const std::vector<int>& cpus = transport ? other_cpus_ : p.realtime ? realtime_cpus_ : all_cpus_;
  if (!set_affinity(tid, cpus)) p.note += (p.note.empty() ? "" : "; ") + std::string("affinity refused");
  p.cpus = cpu_list_text(affinity_of(tid));
  return p;
}

Placement ThreadPolicy::enter(const std::string& name, ThreadClass thread_class) {
  pthread_setname_np(pthread_self(), name.substr(0, 15).c_str());
  return place(own_tid(), name, thread_class);
}

Placement ThreadPolicy::place(pid_t tid, const std::string& name, ThreadClass thread_class) {
  // Under the lock settle_unplaced() holds too: a thread is placed wholly before or after it looks.
  std::lock_guard lock(mutex_);
  const Placement p = apply(tid, thread_class);
  known_.erase(std::remove_if(known_.begin(), known_.end(), [&](const Known& k) { return k.tid == tid; }), known_.end());
  known_.push_back({tid, name, thread_class});
  return p;
}

bool ThreadPolicy::reapply_own() {
  const pid_t tid = own_tid();
  std::lock_guard lock(mutex_);
  const auto it = std::find_if(known_.begin(), known_.end(), [&](const Known& k) { return k.tid == tid; });
  if (it == known_.end() || it->thread_class == ThreadClass::kKeepAwake) return false;
  apply(tid, it->thread_class);
  return true;
}

std::vector<pid_t> ThreadPolicy::threads_of(ThreadClass thread_class) const {
  std::lock_guard lock(mutex_);
  std::vector<pid_t> tids;
  for (const Known& k : known_)
    if (k.thread_class == thread_class) tids.push_back(k.tid);
  return tids;
}

void ThreadPolicy::adopt(pid_t tid, const std::string& name, ThreadClass thread_class) {
  std::lock_guard lock(mutex_);
  known_.erase(std::remove_if(known_.begin(), known_.end(), [&](const Known& k) { return k.tid == tid; }), known_.end());
  known_.push_back({tid, name, thread_class});
}

int ThreadPolicy::settle_unplaced() {
  std::lock_guard lock(mutex_);
  std::vector<pid_t> unplaced;
  for (pid_t tid : own_thread_ids())
    if (std::none_of(known_.begin(), known_.end(), [&](const Known& k) { return k.tid == tid; }) &&
        sched_getscheduler(tid) != SCHED_IDLE)  // a keep-awake spinner is never made a helper
      unplaced.push_back(tid);
  int moved = 0;
  for (pid_t tid : unplaced) {
    const std::string before = scheduling_of(tid) + cpu_list_text(affinity_of(tid));
    apply(tid, ThreadClass::kHelper);
    moved += before != scheduling_of(tid) + cpu_list_text(affinity_of(tid));
  }
  return moved;
}

std::string ThreadPolicy::lock_memory() {
  std::lock_guard lock(mutex_);
  if (!memory_.empty()) return memory_;
  // Freed heap stays in the process: a later allocation (there should be none on a loop) never faults.
  mallopt(M_TRIM_THRESHOLD, -1);
  if (mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) == 0)
    memory_ = "memory locked as touched (mlockall, MCL_ONFAULT)";
  else
    memory_ = std::string("memory not locked: ") + std::strerror(errno) +
              " (grant it with LimitMEMLOCK=infinity or CAP_IPC_LOCK)";
  return memory_;
}

void ThreadPolicy::prefault_stack(size_t bytes) {
  // A volatile buffer the compiler cannot drop, one write per page.
  volatile char* stack = static_cast<volatile char*>(alloca(bytes));
  for (size_t i = 0; i < bytes; i += 4096) stack[i] = 0;
}

std::string ThreadPolicy::table() const {
  std::lock_guard lock(mutex_);
  std::ostringstream out;
  out << "tid     name             class   scheduling     cpus";
  for (pid_t tid : own_thread_ids()) {
    const auto it = std::find_if(known_.begin(), known_.end(), [&](const Known& k) { return k.tid == tid; });
    const std::string name = it != known_.end() ? it->name : thread_name(tid);
    const ThreadClass c = it != known_.end() ? it->thread_class : ThreadClass::kHelper;
    char line[160];
    std::snprintf(line, sizeof(line), "\n%-7d %-16.16s %-7s %-14s %s", static_cast<int>(tid), name.c_str(),
                  thread_class_name(c), scheduling_of(tid).c_str(), cpu_list_text(affinity_of(tid)).c_str());
    out << line;
  }
  return out.str();
}

}  // namespace mf::realtime
