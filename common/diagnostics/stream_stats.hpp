#pragma once
// What one reader has seen of a topic: samples, measured rate over a sliding window, samples missing from each
// writer's sequence numbers, instances, and the time since the last sample. Fed by the reader's thread, read by
// the printing thread (under a mutex: neither is real-time).
#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <vector>

namespace mf::diagnostics {

struct StreamSnapshot {
  uint64_t received = 0;
  uint64_t lost = 0;           // gaps in the writers' sequence numbers: written, but not received here
  double rate_hz = 0;          // written per second over the window, from the writers' sequence numbers (so a
                               // reader that misses samples still measures the writers' rate); 0 with fewer
                               // than two samples from any writer in the window
  double age_s = -1;           // since the last sample; -1: none yet
  size_t instances = 0;        // distinct keys seen in the window (1 for an unkeyed topic)
  size_t writers_seen = 0;     // distinct writers that sent a sample
};

class StreamStats {
 public:
  explicit StreamStats(double window_s = 1.0) : window_ns_(static_cast<int64_t>(window_s * 1e9)) {}

  // source_ns: the writer's timestamp (its clock times the rate, so a reader whose thread runs late does not
  // shorten the span); writer: the writer's GUID; sequence: the sample's sequence number from that writer;
  // instance: its key handle.
  void on_sample(int64_t reception_ns, int64_t source_ns, const std::array<uint8_t, 16>& writer, uint64_t sequence,
                 const std::array<uint8_t, 16>& instance);
  StreamSnapshot snapshot(int64_t now_ns) const;

 private:
  struct Arrival {
    int64_t t_ns;
    int64_t source_ns;
    std::array<uint8_t, 16> instance;
    std::array<uint8_t, 16> writer;
    uint64_t sequence;
  };
  void trim(int64_t now_ns) const;

  int64_t window_ns_;
  mutable std::mutex mutex_;
  mutable std::vector<Arrival> arrivals_;  // within the window, oldest first
  mutable size_t head_ = 0;                // first live element of arrivals_
  std::map<std::array<uint8_t, 16>, uint64_t> last_sequence_;
  uint64_t received_ = 0;
  uint64_t lost_ = 0;
  int64_t last_ns_ = -1;
};

}  // namespace mf::diagnostics
