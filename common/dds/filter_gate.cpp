#include "common/dds/filter_gate.hpp"

#include <chrono>
#include <sched.h>

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/realtime/thread_policy.hpp"

namespace mf::dds {

namespace {

// The scheduling a changing thread had before close() raised it, restored at its next open().
struct Raised {
  bool raised = false;
  int policy = SCHED_OTHER;
  sched_param param{};
};
thread_local Raised t_raised;

// The kernel's calls, on the calling thread (0), not pthread_{get,set}schedparam: glibc keeps what a thread last set
// for itself and answers from that, blind to a placement another thread made since (ThreadPolicy::place).
void raise_this_thread() {
  if (t_raised.raised) return;
  Raised r;
  r.policy = sched_getscheduler(0);
  if (r.policy < 0 || sched_getparam(0, &r.param) != 0) return;
  if (r.policy == SCHED_FIFO && r.param.sched_priority >= kGateChangePriority) return;
  sched_param high{};
  high.sched_priority = kGateChangePriority;
  if (sched_setscheduler(0, SCHED_FIFO, &high) != 0) return;  // no permission: it runs as it was
  r.raised = true;
  t_raised = r;
}

// What it had before close(), unless the thread policy placed it meanwhile: a service places its DDS threads as it
// becomes active, while discovery may be in the middle of a change, and the scheduling saved before would undo the
// placement (traced: an amplifier's discovery thread left at normal priority, starved by the loops for 20 ms while
// holding what the section's receive thread needed; its targets 25 ms late, the section fail-safe).
void restore_this_thread() {
  if (!t_raised.raised) return;
  t_raised.raised = false;
  if (mf::realtime::ThreadPolicy::instance().reapply_own()) return;
  sched_setscheduler(0, t_raised.policy, &t_raised.param);
}

// The gates this thread closed and has not opened again: only the thread that closed a gate opens it. A match callback
// on another discovery thread (Fast DDS receives discovery over shared memory and UDP on different threads) must not
// open a gate in the middle of this thread's change.
struct HeldGates {
  std::array<const FilterGate*, 8> gates{};
  bool take(const FilterGate* g) {
    for (auto& held : gates)
      if (held == g) {
        held = nullptr;
        return true;
      }
    return false;
  }
  void put(const FilterGate* g) {
    for (auto& held : gates)
      if (!held) {
        held = g;
        return;
      }
  }
};
thread_local HeldGates t_held;

}  // namespace

void FilterGate::close() {
  raise_this_thread();
  closers_.fetch_add(1);
  t_held.put(this);
  drain();
}

// However long the write in flight takes (a writer preempted mid-write, measured: an ordinary-priority writer beside
// a busy process), up to kGateDrainLimitNs: going ahead before it ends is the crash. Spin briefly, then sleep, so
// that a writer preempted on this CPU gets it back. A drain that outlasted half the stale time is done again from a
// fresh close time: a writer may have taken the gate for stale meanwhile (measured: the crash again, 2 in 80).
void FilterGate::drain() {
  const int64_t start_ns = monotonic_ns();
  bool reported = false;
  do {
    closed_at_ns_.store(monotonic_ns());
    for (int spins = 0; writing_.load() > 0; ++spins) {
      if (spins <= 2000) continue;
      const int64_t waited_ns = monotonic_ns() - start_ns;
      if (!reported && waited_ns >= kGateDrainReportNs) {
        reported = true;
        spdlog::warn("a reader's filter on {} waits for a write in flight ({} ms so far)", type_name_,
                     waited_ns / 1'000'000);
      }
      if (waited_ns >= kGateDrainLimitNs) {
        forced_.fetch_add(1, std::memory_order_relaxed);
        spdlog::error("a reader's filter on {} changes with a write still in flight after {} ms", type_name_,
                      waited_ns / 1'000'000);
        return;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(10));
    }
  } while (monotonic_ns() - closed_at_ns_.load() >= kGateStaleNs / 2);
}

void FilterGate::open() {
  if (t_held.take(this)) closers_.fetch_sub(1);
  restore_this_thread();
}

// Sequentially consistent on both sides (Dekker): a change that closes and then sees no write in flight, and a write
// that enters and then sees the gate open, cannot both go ahead.
bool FilterGate::enter() {
  // A writer that keeps finding the gate closed does not touch writing_, so the change's drain sees it empty.
  if (closed_recently()) return refuse();
  writing_.fetch_add(1);
  if (!closed_recently()) return true;
  writing_.fetch_sub(1);
  return refuse();
}

void FilterGate::leave() { writing_.fetch_sub(1); }

bool FilterGate::closed_recently() const {
  return closers_.load() > 0 && monotonic_ns() - closed_at_ns_.load() <= kGateStaleNs;
}

bool FilterGate::refuse() {
  skipped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

FilterGate& filter_gate(const std::string& type_name) {
  static std::mutex mutex;
  // Never freed, not even at exit: Fast DDS may delete a filter (which holds its gate) after static destructors ran.
  static auto* gates = new std::map<std::string, std::unique_ptr<FilterGate>>();
  std::lock_guard lock(mutex);
  auto& gate = (*gates)[type_name];
  if (!gate) gate = std::make_unique<FilterGate>(type_name);
  return *gate;
}

}  // namespace mf::dds
