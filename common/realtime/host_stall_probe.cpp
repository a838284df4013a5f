#include "common/realtime/host_stall_probe.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>

#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"

namespace mf::realtime {
namespace {

bool carries_loops(int cpu) {
  const auto& rt = ThreadPolicy::instance().realtime_cpus();
  return std::find(rt.begin(), rt.end(), cpu) != rt.end();
}

// The first CPU that carries no loop; the first CPU if every one does (the witness is above the loops there).
int quiet_cpu() {
  const auto& policy = ThreadPolicy::instance();
  for (const int c : policy.all_cpus())
    if (!carries_loops(c)) return c;
  return policy.all_cpus().empty() ? 0 : policy.all_cpus().front();
}

}  // namespace

HostStallProbe::HostStallProbe(const HostStallProbeOptions& options) : options_(options), thread_([this] { run(); }) {
  while (!placed_.load()) std::this_thread::yield();
}

HostStallProbe::~HostStallProbe() {
  stop_ = true;
  thread_.join();
}

void HostStallProbe::run() {
  const int cpu = options_.cpu >= 0 ? options_.cpu : quiet_cpu();
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  const bool pinned = pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
  sched_param p{};
  p.sched_priority = options_.priority;
  const bool fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  placement_ = std::string(fifo ? "SCHED_FIFO " + std::to_string(options_.priority) : "normal scheduling (no real-time permission)") +
               (pinned ? " on CPU " + std::to_string(cpu) : " on any CPU") +
               (!pinned ? "" : !carries_loops(cpu) ? ", beside no loop" : fifo ? ", above the loops" : ", among the loops");
  placed_ = true;
  PeriodicTimer timer(1'000'000);  // the loops' own clock: absolute deadlines, re-anchored after a stall
  while (!stop_.load(std::memory_order_relaxed)) {
    timer.wait_next();
    const int64_t late = timer.lateness_ns();
    wakeups_.fetch_add(1, std::memory_order_relaxed);
    if (late < 5'000'000 && late < options_.keep_from_ns && late <= max_late_ns_.load(std::memory_order_relaxed)) continue;
    timespec wall{};
    clock_gettime(CLOCK_REALTIME, &wall);
    const int64_t at_ns = static_cast<int64_t>(wall.tv_sec) * 1'000'000'000 + wall.tv_nsec;
    if (late >= 5'000'000) late_over_5ms_.fetch_add(1, std::memory_order_relaxed);
    if (late >= options_.keep_from_ns) keep(at_ns, late);
    if (late > max_late_ns_.load(std::memory_order_relaxed)) {
      max_late_ns_.store(late, std::memory_order_relaxed);
      max_late_at_ns_.store(at_ns, std::memory_order_relaxed);
    }
  }
}

void HostStallProbe::keep(int64_t at_ns, int64_t late_ns) {
  std::unique_lock lock(stalls_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  // The wake-up after a stall's is late by the same stall less a period (the timer catches up one cycle): one stall.
  if (stalls_kept_ > 0) {
    HostStall& last = stalls_[(stalls_kept_ - 1) % kKeptStalls];
    if (at_ns - last.at_ns < 2'000'000) {
      last.late_ns = std::max(last.late_ns, late_ns);
      return;
    }
  }
  stalls_[stalls_kept_++ % kKeptStalls] = {at_ns, late_ns};
}

HostStallSnapshot HostStallProbe::snapshot() const {
  HostStallSnapshot s;
  s.wakeups = wakeups_.load();
  s.max_late_ns = max_late_ns_.load();
  s.max_late_at_ns = max_late_at_ns_.load();
  s.late_over_5ms = late_over_5ms_.load();
  s.placement = placement_;
  std::lock_guard lock(stalls_mutex_);
  const uint64_t first = stalls_kept_ > kKeptStalls ? stalls_kept_ - kKeptStalls : 0;
  for (uint64_t i = first; i < stalls_kept_; ++i) s.stalls.push_back(stalls_[i % kKeptStalls]);
  return s;
}

}  // namespace mf::realtime
