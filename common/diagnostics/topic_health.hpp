#pragma once
// Whether a topic flows as deploy/topics.textproto says it should, like a topic state monitor: a verdict per topic
// from its expected rate and deadline and what the spy measured and the services reported.
#include <cstdint>
#include <string>

#include "common/diagnostics/stream_stats.hpp"

namespace mf::diagnostics {

struct TopicExpectation {
  std::string topic;
  std::string writer;          // the service that should write it
  double rate_hz = 0;          // per instance; 0 for "on change", "on demand", "once", ...
  double deadline_s = 0;       // the topic table's deadline_s, else the reader profile's deadline; 0: none
};

// The lowest rate named in a topic table rate text ("1 kHz", "500 Hz", "sensor rate (1 kHz / 500 Hz)"); 0 when it
// names none ("on change").
double expected_rate_hz(const std::string& rate_text);

struct TopicObservation {
  StreamSnapshot stream;
  int writers = 0;                  // writers discovered now
  uint64_t deadline_missed = 0;     // the spy's own reader plus what the services reported on mf/events
  uint64_t liveliness_changes = 0;
  uint64_t reported_lost = 0;       // samples the services reported lost on mf/events
};

enum class TopicState { kOk, kIdle, kNoWriter, kNotReceived, kTimedOut, kRateLow };

const char* topic_state_name(TopicState state);  // "OK", "NO WRITER", "NOT RECEIVED", "TIMED OUT", "RATE LOW"

struct TopicVerdict {
  TopicState state = TopicState::kOk;
  std::string reason;  // why, in words, with the numbers
  bool flagged() const { return state != TopicState::kOk && state != TopicState::kIdle; }
};

// A periodic topic times out when its last sample is older than kTimeoutDeadlines deadline periods (or, without a
// deadline, that many nominal periods), and runs low under kRateLowFraction of its rate.
inline constexpr double kTimeoutDeadlines = 2.0;
inline constexpr double kRateLowFraction = 0.9;

TopicVerdict judge_topic(const TopicExpectation& expected, const TopicObservation& observed);

}  // namespace mf::diagnostics
