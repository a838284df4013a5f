#include "common/realtime/core_keep_awake.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/file.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

void spin(int cpu, const std::atomic<bool>& stop) {
  pthread_setname_np(pthread_self(), "mf-keepawake");
  // Known to the policy first, then placed: a settle_unplaced() before this made it a helper, which the lines
  // below undo; one after leaves it alone. Placed first and known after, a settle in between would leave a
  // busy loop at a helper's nice -10 on every core.
  ThreadPolicy::instance().adopt(static_cast<pid_t>(syscall(SYS_gettid)), "mf-keepawake", ThreadClass::kKeepAwake);
  // Everything that can take a kernel lock (the move to its core, its stack's pages) while it still runs at a
  // helper's priority; idle priority last, after which it only spins: a thread at idle priority preempted inside
  // a page fault would hold the process's memory map lock against every other thread's mmap.
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof(set), &set) != 0) return;
  ThreadPolicy::prefault_stack(64 * 1024);
  sched_param param{};
  if (sched_setscheduler(0, SCHED_IDLE, &param) != 0) return;
  // Plain work, no pause instruction: a hypervisor may take a run of pauses for a vCPU spinning on a lock and
  // deschedule it (pause-loop exiting), the very stall this is here to prevent.
  volatile uint64_t spins = 0;
  while (!stop.load(std::memory_order_relaxed))
    for (int i = 0; i < 1024; ++i) spins = spins + 1;
}

}  // namespace

bool CoreKeepAwake::enabled_by_environment() {
  const char* v = std::getenv("MAGFLOOR_KEEP_AWAKE");
  return !(v && std::strcmp(v, "off") == 0);
}

std::string CoreKeepAwake::lock_path(int cpu) {
  const char* dir = std::getenv("MAGFLOOR_KEEP_AWAKE_DIR");
  return std::string(dir && *dir ? dir : "/dev/shm") + "/magfloor_keep_awake_cpu" + std::to_string(cpu);
}

std::vector<int> CoreKeepAwake::poll(const std::vector<int>& cpus) {
  std::vector<int> taken;
  for (int cpu : cpus) {
    if (std::any_of(spinners_.begin(), spinners_.end(), [&](const auto& s) { return s->cpu == cpu; })) continue;
    const int fd = ::open(lock_path(cpu).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {  // another process keeps this core awake
      ::close(fd);
      continue;
    }
    auto s = std::make_unique<Spinner>();
    s->cpu = cpu;
    s->lock_fd = fd;
    s->thread = std::thread(spin, cpu, std::cref(s->stop));
    spinners_.push_back(std::move(s));
    taken.push_back(cpu);
  }
  return taken;
}

std::vector<int> CoreKeepAwake::held() const {
  std::vector<int> out;
  for (const auto& s : spinners_) out.push_back(s->cpu);
  return out;
}

CoreKeepAwake::~CoreKeepAwake() {
  for (auto& s : spinners_) {
    s->stop = true;
    if (s->thread.joinable()) s->thread.join();
    ::close(s->lock_fd);  // the lock goes with it: another process's poll() takes the core over
  }
}

}  // namespace mf::realtime
