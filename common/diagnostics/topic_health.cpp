#include "common/diagnostics/topic_health.hpp"

#include <algorithm>
#include <regex>

#include <fmt/format.h>

namespace mf::diagnostics {

double expected_rate_hz(const std::string& rate_text) {
  static const std::regex number_unit(R"(([0-9]+(?:\.[0-9]+)?)\s*(kHz|Hz))");
  double lowest = 0;
  for (auto it = std::sregex_iterator(rate_text.begin(), rate_text.end(), number_unit); it != std::sregex_iterator();
       ++it) {
    const double hz = std::stod((*it)[1]) * ((*it)[2] == "kHz" ? 1000.0 : 1.0);
    lowest = lowest == 0 ? hz : std::min(lowest, hz);
  }
  return lowest;
}

const char* topic_state_name(TopicState state) {
  switch (state) {
    case TopicState::kOk: return "OK";
    case TopicState::kIdle: return "IDLE";
    case TopicState::kNoWriter: return "NO WRITER";
    case TopicState::kNotReceived: return "NOT RECEIVED";
    case TopicState::kTimedOut: return "TIMED OUT";
    case TopicState::kRateLow: return "RATE LOW";
  }
  return "?";
}

TopicVerdict judge_topic(const TopicExpectation& expected, const TopicObservation& observed) {
  const StreamSnapshot& s = observed.stream;
  const bool periodic = expected.rate_hz > 0;
  if (observed.writers == 0 && s.received == 0) {
    if (!periodic) return {TopicState::kIdle, "no writer (not periodic)"};
    return {TopicState::kNoWriter, fmt::format("no writer discovered; {} should write it", expected.writer)};
  }
  if (s.received == 0) {
    if (!periodic) return {TopicState::kIdle, fmt::format("{} writer(s), nothing written yet", observed.writers)};
    return {TopicState::kNotReceived, fmt::format("{} writer(s) but no sample received", observed.writers)};
  }
  if (!periodic) return {TopicState::kOk, ""};
  const double timeout_s = kTimeoutDeadlines * (expected.deadline_s > 0 ? expected.deadline_s : 1.0 / expected.rate_hz);
  if (s.age_s > timeout_s)
    return {TopicState::kTimedOut,
            fmt::format("last sample {:.0f} ms ago (timeout {:.0f} ms){}", s.age_s * 1e3, timeout_s * 1e3,
                        observed.writers == 0 ? "; its writer is gone" : "")};
  const double per_instance = s.rate_hz / static_cast<double>(std::max<size_t>(s.instances, 1));
  if (per_instance < kRateLowFraction * expected.rate_hz)
    return {TopicState::kRateLow, fmt::format("{:.1f} Hz per instance, expected {:.0f} Hz", per_instance,
                                              expected.rate_hz)};
  return {TopicState::kOk, ""};
}

}  // namespace mf::diagnostics
