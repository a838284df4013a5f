#pragma once
// Where a process reports what happened (deadline misses, shut-offs, faults). DDS-free: the cores and the
// listeners post EventRecords; EventPublisher turns them into mf/events samples on its own thread.
#include <cstdint>
#include <string>

namespace mf::dds {

enum class EventSeverity { kInfo, kWarning, kError, kShutoff };

enum class EventKind {
  kGeneric,
  kDeadlineMissed,
  kLivelinessLost,
  kSampleLost,
  kShutoff,
  kFailsafe,
  kFault,
  kModeChange,
  kCommandRefused,
  kConfigError,
  kSecurity,
};

struct EventRecord {
  EventSeverity severity = EventSeverity::kInfo;
  EventKind kind = EventKind::kGeneric;
  std::string topic;
  std::string text;
  uint64_t count = 0;
  int mover_id = -1;
  int section_id = -1;
  int64_t measured_ns = 0;  // when it happened; 0: now
};

class EventSink {
 public:
  virtual ~EventSink() = default;
  // Thread-safe; never blocks for long (DDS listeners call it).
  virtual void post(EventRecord event) = 0;
};

}  // namespace mf::dds
