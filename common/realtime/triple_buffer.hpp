#pragma once
// The newest value from one thread to another without a lock (a triple buffer): the writer never waits, the reader
// never waits, and the reader always gets a whole value. For the fieldbus thread of an amplifier: DDS hands it the
// latest targets and takes its feedback on threads of their own, so that nothing DDS does (a transport stuck on a
// dead peer's shared memory, a lock held by a receive thread) can delay the fail-safe.
#include <array>
#include <atomic>
#include <cstdint>

namespace mf::realtime {

template <class T>
class TripleBuffer {
 public:
  // Writer side: the slot to fill, then publish().
  T& write_slot() { return slots_[write_]; }
  void publish() {
    // Swap the written slot with the middle one, marking it new.
    const uint8_t old = middle_.exchange(static_cast<uint8_t>(write_ | kNew), std::memory_order_acq_rel);
    write_ = old & kIndex;
  }
  // Reader side: true and a fresh value in `out` if one was published since the last take.
  bool take(T& out) {
    if (!(middle_.load(std::memory_order_acquire) & kNew)) return false;
    const uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = old & kIndex;
    out = slots_[read_];
    return true;
  }

 private:
  static constexpr uint8_t kIndex = 0x3, kNew = 0x4;
  std::array<T, 3> slots_{};
  uint8_t write_ = 0;
  uint8_t read_ = 1;
  std::atomic<uint8_t> middle_{2};
};

}  // namespace mf::realtime
