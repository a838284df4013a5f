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
// topic type closes between the two: the change waits for a write in flight to finish, and a stream's write that
// finds the gate closed is skipped rather than made to wait (the next sample follows a cycle later); any other write
// (a command, a reply, an event: never lost) waits it out (Writer::write). A gate left closed by a
// change that ends without a match change (a reader altering its filter) opens by itself after kGateStaleNs.
#include <atomic>
#include <cstdint>
#include <string>

namespace mf::dds {

// At most this many consecutive 1 kHz samples are skipped by a gate nobody opened: fewer than the controller's pose
// staleness (5 frames) and the amplifiers' target silence (25 ms) tolerate.
inline constexpr int64_t kGateStaleNs = 3'000'000;
// How long a change waits for a write in flight (microseconds, unless the writer was preempted mid-write).
inline constexpr int64_t kGateDrainNs = 1'000'000;

class FilterGate {
 public:
  // The discovery side: a writer-side filter of this type is about to be made, changed or deleted.
  void close();
  // The writer's listener: the match change is complete.
  void open();
  // The writer side: true if the write may go ahead (then leave() after it), false to skip it.
  bool enter();
  void leave();
  // Writes that found the gate closed (skipped, or retried if not a stream's).
  uint64_t skipped() const { return skipped_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int64_t> closed_at_ns_{0};  // 0: open
  std::atomic<int> writing_{0};
  std::atomic<uint64_t> skipped_{0};
};

// This process's gate for a topic type (by its DDS type name), made on first use and kept for the process's life.
FilterGate& filter_gate(const std::string& type_name);

}  // namespace mf::dds
