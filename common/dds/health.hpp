#pragma once
// What DDS tells about one writer or reader, as counters any thread can read (the listener writes them).
#include <atomic>
#include <cstdint>
#include <string>

namespace mf::dds {

struct HealthSnapshot {
  uint64_t deadline_missed = 0;     // offered (writer) or requested (reader) deadline misses, total
  uint64_t liveliness_lost = 0;     // writer: times it failed to assert; reader: times a writer became not alive
  uint64_t liveliness_regained = 0; // reader: times a writer became alive again
  uint64_t samples_lost = 0;        // reader: samples that never arrived
  uint64_t samples_rejected = 0;
  uint64_t incompatible_qos = 0;
  int32_t matched = 0;              // current number of matched peers
};

struct EntityHealth {
  std::atomic<uint64_t> deadline_missed{0};
  std::atomic<uint64_t> liveliness_lost{0};
  std::atomic<uint64_t> liveliness_regained{0};
  std::atomic<uint64_t> samples_lost{0};
  std::atomic<uint64_t> samples_rejected{0};
  std::atomic<uint64_t> incompatible_qos{0};
  std::atomic<int32_t> matched{0};

  HealthSnapshot snapshot() const {
    return {deadline_missed.load(), liveliness_lost.load(), liveliness_regained.load(), samples_lost.load(),
            samples_rejected.load(), incompatible_qos.load(), matched.load()};
  }
};

}  // namespace mf::dds
