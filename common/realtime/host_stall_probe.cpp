#include "common/realtime/host_stall_probe.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>

#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

// The first CPU that carries no loop; the real-time one if the host has no other.
int quiet_cpu() {
  const auto& policy = ThreadPolicy::instance();
  for (const int c : policy.all_cpus())
    if (std::find(policy.realtime_cpus().begin(), policy.realtime_cpus().end(), c) == policy.realtime_cpus().end())
      return c;
  return policy.all_cpus().empty() ? 0 : policy.all_cpus().front();
}

}  // namespace

HostStallProbe::HostStallProbe() : thread_([this] { run(); }) {
  while (!placed_.load()) std::this_thread::yield();
}

HostStallProbe::~HostStallProbe() {
  stop_ = true;
  thread_.join();
}

void HostStallProbe::run() {
  const int cpu = quiet_cpu();
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  const bool pinned = pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
  sched_param p{};
  p.sched_priority = kPriority;
  const bool fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  placement_ = std::string(fifo ? "SCHED_FIFO " + std::to_string(kPriority) : "normal scheduling (no real-time permission)") +
               (pinned ? " on CPU " + std::to_string(cpu) : " on any CPU");
  placed_ = true;
  PeriodicTimer timer(1'000'000);  // the loops' own clock: absolute deadlines, re-anchored after a stall
  while (!stop_.load(std::memory_order_relaxed)) {
    timer.wait_next();
    const int64_t late = timer.lateness_ns();
    wakeups_.fetch_add(1, std::memory_order_relaxed);
    if (late >= 5'000'000) late_over_5ms_.fetch_add(1, std::memory_order_relaxed);
    if (late > max_late_ns_.load(std::memory_order_relaxed)) {
      timespec wall{};
      clock_gettime(CLOCK_REALTIME, &wall);
      max_late_ns_.store(late, std::memory_order_relaxed);
      max_late_at_ns_.store(static_cast<int64_t>(wall.tv_sec) * 1'000'000'000 + wall.tv_nsec, std::memory_order_relaxed);
    }
  }
}

HostStallSnapshot HostStallProbe::snapshot() const {
  HostStallSnapshot s;
  s.wakeups = wakeups_.load();
  s.max_late_ns = max_late_ns_.load();
  s.max_late_at_ns = max_late_at_ns_.load();
  s.late_over_5ms = late_over_5ms_.load();
  s.placement = placement_;
  return s;
}

}  // namespace mf::realtime
