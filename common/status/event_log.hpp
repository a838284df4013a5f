#pragma once
// What `ctl events` prints of mf/events. Every writer keeps its last 256 events and hands them to a new reader
// writer by writer, so they arrive grouped by source: they are put in time order. Events below a severity are left
// out (--severity). And one reader's deadline misses on one topic are folded into one line per second: a late
// stream is reported once a second by each of its readers, and 685 such lines in 10 s buried a shut-off. DDS-free.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/dds/event_sink.hpp"

namespace mf::status {

struct LoggedEvent {
  std::string source;       // the service instance that raised it
  mf::dds::EventRecord event;  // measured_ns: when it happened (CLOCK_REALTIME)
  int folded = 1;           // how many deadline-miss events this line stands for
};

// "info", "warning", "error" or "shutoff"; nullopt for anything else.
std::optional<mf::dds::EventSeverity> parse_severity(const std::string& name);

// The events of a window: at `min` or above, in time order, each source's deadline misses on a topic folded into
// the first of each second (its count the largest of them).
std::vector<LoggedEvent> arrange(std::vector<LoggedEvent> events, mf::dds::EventSeverity min);

// The same rules for `events --follow`, one event at a time: false for one left out or folded into a line already
// printed this second; the next line printed for that source and topic says how many it stands for.
class FollowFilter {
 public:
  explicit FollowFilter(mf::dds::EventSeverity min) : min_(min) {}
  bool show(LoggedEvent& e);

 private:
  mf::dds::EventSeverity min_;
  struct Shown {
    int64_t second = -1;
    int folded_since = 0;
  };
  std::map<std::pair<std::string, std::string>, Shown> shown_;  // by (source, topic)
};

}  // namespace mf::status
