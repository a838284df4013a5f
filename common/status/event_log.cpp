#include "common/status/event_log.hpp"

#include <algorithm>

namespace mf::status {
namespace {

constexpr int64_t kSecondNs = 1'000'000'000;

bool is_deadline_miss(const LoggedEvent& e) { return e.event.kind == mf::dds::EventKind::kDeadlineMissed; }

}  // namespace

std::optional<mf::dds::EventSeverity> parse_severity(const std::string& name) {
  if (name == "info") return mf::dds::EventSeverity::kInfo;
  if (name == "warning") return mf::dds::EventSeverity::kWarning;
  if (name == "error") return mf::dds::EventSeverity::kError;
  if (name == "shutoff") return mf::dds::EventSeverity::kShutoff;
  return std::nullopt;
}

std::vector<LoggedEvent> arrange(std::vector<LoggedEvent> events, mf::dds::EventSeverity min) {
  events.erase(std::remove_if(events.begin(), events.end(), [min](const LoggedEvent& e) { return e.event.severity < min; }),
               events.end());
  std::stable_sort(events.begin(), events.end(),
                   [](const LoggedEvent& a, const LoggedEvent& b) { return a.event.measured_ns < b.event.measured_ns; });
  std::vector<LoggedEvent> out;
  std::map<std::pair<std::string, std::string>, size_t> line_of;  // (source, topic) -> its line this second
  for (auto& e : events) {
    if (is_deadline_miss(e)) {
      const auto key = std::make_pair(e.source, e.event.topic);
      const auto it = line_of.find(key);
      if (it != line_of.end() && e.event.measured_ns / kSecondNs == out[it->second].event.measured_ns / kSecondNs) {
        LoggedEvent& line = out[it->second];
        line.folded += e.folded;
        line.event.count = std::max(line.event.count, e.event.count);
        continue;
      }
      line_of[key] = out.size();
    }
    out.push_back(std::move(e));
  }
  return out;
}

bool FollowFilter::show(LoggedEvent& e) {
  if (e.event.severity < min_) return false;
  if (!is_deadline_miss(e)) return true;
  Shown& s = shown_[{e.source, e.event.topic}];
  const int64_t second = e.event.measured_ns / kSecondNs;
  if (second == s.second) {
    ++s.folded_since;
    return false;
  }
  e.folded += s.folded_since;
  s = {second, 0};
  return true;
}

}  // namespace mf::status
