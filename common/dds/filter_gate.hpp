#pragma once
// Fast DDS 2.9 adds and removes a remote reader's writer-side content filter without the writer's lock:
// StatefulWriter::matched_reader_add/remove call DataWriterImpl::process_reader_filter_info / remove_reader_filter
// "without locks taken", on the discovery thread, while a write on the service's own thread walks the same map of
// filters (ReaderFilterCollection::update_filter_info, under the writer's mutex). A filtered reader that leaves while
// its writer writes can make the write call a filter that is gone: pose-fusion was killed by SIGSEGV so when the
// controller (a filtered reader of mf/pose) left. Fast DDS 3 takes the writer's mutex there; Debian's 2.9 does not.
//
// Our filter factories (section_filter.cpp) are called on that thread as the change begins (the filter made or
// deleted), and the writer's listener hears the match change right after it ends (EDP's onWriterMatched). A gate per
// topic type closes between the two: the change waits for a write in flight to finish (up to kGateDrainLimitNs),
// and a stream's write that finds the gate closed is skipped rather than made to wait (the next sample follows a
// cycle later); any other write (a command, a reply, an event: never lost) waits it out (Writer::write). A gate
// left closed by a change that ends without a match change (a reader altering its filter) opens by itself after
// kGateStaleNs.
#include <atomic>
#include <cstdint>
#include <string>
#include <utility>

#include "common/realtime/flow_priority.hpp"

namespace mf::dds {

// A gate nobody opened opens by itself after this long. It must outlast any real change: a change whose thread was
// preempted between closing and changing the map, with the gate already open again, was the crash once more (the
// contract case beside a busy process: 14 of 80 runs killed with 3 ms here, 0 of 40 with longer). The changing
// thread is raised above the loops while the gate is closed (FilterGate::close), so a real change takes
// microseconds; only a change that ends without a match callback (a reader altering its filter, which none of ours
// does) waits this out, its writers skipping up to 20 samples of a 1 kHz stream.
inline constexpr int64_t kGateStaleNs = 20'000'000;

// A change that has waited this long for a write in flight says so, and after kGateDrainLimitNs goes ahead. A
// write that takes a second is blocked inside Fast DDS (on the writer's mutex or its history), not walking the
// filters; a discovery thread that waited on it for ever would stop its participant's discovery and, with it, a
// stack's start-up.
inline constexpr int64_t kGateDrainReportNs = 100'000'000;
inline constexpr int64_t kGateDrainLimitNs = 1'000'000'000;

// Above every service's loops (common/realtime/flow_priority.hpp): no loop preempts a change it waits for.
inline constexpr int kGateChangePriority = mf::realtime::kHighestLoopPriority + 1;

class FilterGate {
 public:
  explicit FilterGate(std::string type_name = "") : type_name_(std::move(type_name)) {}
  // The discovery side: a writer-side filter of this type is about to be made, changed or deleted. The calling
  // thread runs at SCHED_FIFO kGateChangePriority (above every loop) until it opens a gate again, where permitted.
  void close();
  // The writer's listener: the match change is complete (the calling thread's own scheduling back). Opens only a
  // gate this thread closed.
  void open();
  // The writer side: true if the write may go ahead (then leave() after it), false to skip it.
  bool enter();
  void leave();
  // Writes that found the gate closed (skipped, or retried if not a stream's).
  uint64_t skipped() const { return skipped_.load(std::memory_order_relaxed); }
  // Changes that went ahead after kGateDrainLimitNs with a write still in flight.
  uint64_t forced() const { return forced_.load(std::memory_order_relaxed); }

 private:
  bool closed_recently() const;
  bool refuse();
  void drain();

  const std::string type_name_;

  std::atomic<int> closers_{0};           // threads in a change of this type's filters (open: 0)
  std::atomic<int64_t> closed_at_ns_{0};  // the latest close
  std::atomic<int> writing_{0};
  std::atomic<uint64_t> skipped_{0};
  std::atomic<uint64_t> forced_{0};
};

// This process's gate for a topic type (by its DDS type name), made on first use and kept for the process's life.
FilterGate& filter_gate(const std::string& type_name);

}  // namespace mf::dds
