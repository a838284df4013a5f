#include "common/realtime/core_keep_awake.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/file.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

int64_t clock_ns(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}
int64_t monotonic_ns() { return clock_ns(CLOCK_MONOTONIC); }
int64_t thread_cpu_ns() { return clock_ns(CLOCK_THREAD_CPUTIME_ID); }

// Not runnable for one period of the kernel's fair server, so that it has nothing to run ahead of the loops;
// wakes every 10 ms to notice a stop.
void step_aside(const std::atomic<bool>& stop) {
  const int64_t until = monotonic_ns() + SpinShare::kStepAsideNs;
  while (!stop.load(std::memory_order_relaxed) && monotonic_ns() < until) {
    timespec t{0, 10'000'000};
    nanosleep(&t, nullptr);
  }
}

void spin(int cpu, const std::atomic<bool>& stop, std::atomic<uint64_t>& steps_aside) {
  pthread_setname_np(pthread_self(), "mf-keepawake");
  // Known to the policy first, then placed: a settle_unplaced() before this made it a helper, which the lines
  // below undo; one after leaves it alone. Placed first and known after, a settle in between would leave a
  // busy loop at a helper's nice -10 on every core.
  ThreadPolicy::instance().adopt(own_tid(), "mf-keepawake", ThreadClass::kKeepAwake);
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
  SpinShare share(monotonic_ns(), thread_cpu_ns());
  while (!stop.load(std::memory_order_relaxed)) {
    for (int i = 0; i < 1024; ++i) spins = spins + 1;
    const int64_t now = monotonic_ns();
    // The thread's CPU clock is a system call, the monotonic clock is not (vDSO): the former once a window only.
    if (!share.window_full(now) || share.update(now, thread_cpu_ns()) != SpinShare::Verdict::kStepAside) continue;
    steps_aside.store(share.steps_aside(), std::memory_order_relaxed);
    step_aside(stop);
    share.restart(monotonic_ns(), thread_cpu_ns());  // its own sleep is no starvation
  }
}

}  // namespace

SpinShare::Verdict SpinShare::update(int64_t now_ns, int64_t cpu_ns) {
  if (!window_full(now_ns)) return Verdict::kSpin;
  const int64_t wall = now_ns - window_start_ns_;
  const bool starved = static_cast<double>(cpu_ns - window_cpu_ns_) < kMinShare * static_cast<double>(wall);
  restart(now_ns, cpu_ns);
  if (!starved) return Verdict::kSpin;
  ++steps_aside_;
  return Verdict::kStepAside;
}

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
    s->thread = std::thread(spin, cpu, std::cref(s->stop), std::ref(s->steps_aside));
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

uint64_t CoreKeepAwake::steps_aside() const {
  uint64_t n = 0;
  for (const auto& s : spinners_) n += s->steps_aside.load(std::memory_order_relaxed);
  return n;
}

CoreKeepAwake::~CoreKeepAwake() {
  for (auto& s : spinners_) {
    s->stop = true;
    if (s->thread.joinable()) s->thread.join();
    ::close(s->lock_fd);  // the lock goes with it: another process's poll() takes the core over
  }
}

std::vector<int> cores_to_keep_awake(const std::vector<int>& realtime_cpus, int host_cpus) {
  if (static_cast<int>(realtime_cpus.size()) >= host_cpus) return {};
  return realtime_cpus;
}

}  // namespace mf::realtime
