#include "common/status/event_log.hpp"

#include <gtest/gtest.h>

namespace mf::status {
namespace {

using mf::dds::EventKind;
using mf::dds::EventSeverity;

LoggedEvent event(const std::string& source, double at_s, EventSeverity sev, EventKind kind, const std::string& topic = "",
                  uint64_t count = 0) {
  LoggedEvent e;
  e.source = source;
  e.event.measured_ns = static_cast<int64_t>(at_s * 1e9);
  e.event.severity = sev;
  e.event.kind = kind;
  e.event.topic = topic;
  e.event.count = count;
  return e;
}

TEST(EventLog, PutsTheSourcesInTimeOrderAndFoldsEachReadersMissesPerSecond) {
  std::vector<LoggedEvent> in;
  // As a new reader gets them: the controller's history first, then the amplifier's.
  in.push_back(event("controller/0", 100.2, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose", 1));
  in.push_back(event("controller/0", 100.5, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose", 4));
  in.push_back(event("controller/0", 100.9, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose", 9));
  in.push_back(event("controller/0", 101.1, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose", 12));
  in.push_back(event("controller/0", 100.6, EventSeverity::kShutoff, EventKind::kShutoff));
  in.push_back(event("amplifier/0", 100.4, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/coil_targets", 3));
  in.push_back(event("amplifier/0", 99.0, EventSeverity::kInfo, EventKind::kModeChange));
  const auto out = arrange(in, EventSeverity::kInfo);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].source, "amplifier/0");  // 99.0
  EXPECT_EQ(out[1].source, "controller/0");  // 100.2, standing for three misses in that second
  EXPECT_EQ(out[1].folded, 3);
  EXPECT_EQ(out[1].event.count, 9u);
  EXPECT_EQ(out[2].event.topic, "mf/coil_targets");  // 100.4: another reader's, not folded
  EXPECT_EQ(out[3].event.kind, EventKind::kShutoff);   // 100.6: not buried
  EXPECT_EQ(out[4].folded, 1);                         // 101.1: the next second
}

TEST(EventLog, LeavesOutWhatIsBelowTheSeverityAsked) {
  std::vector<LoggedEvent> in{event("a", 1, EventSeverity::kInfo, EventKind::kModeChange),
                              event("a", 2, EventSeverity::kWarning, EventKind::kDeadlineMissed, "t"),
                              event("b", 3, EventSeverity::kShutoff, EventKind::kShutoff)};
  EXPECT_EQ(arrange(in, EventSeverity::kError).size(), 1u);
  EXPECT_EQ(arrange(in, EventSeverity::kWarning).size(), 2u);
  EXPECT_EQ(parse_severity("error"), EventSeverity::kError);
  EXPECT_FALSE(parse_severity("loud").has_value());
}

TEST(EventLog, FollowingPrintsOneMissLinePerReaderAndSecondAndSaysHowManyItStandsFor) {
  FollowFilter f(EventSeverity::kInfo);
  auto a = event("c", 10.1, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose");
  auto b = event("c", 10.4, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose");
  auto c = event("c", 10.8, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose");
  auto other = event("d", 10.5, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose");
  auto shutoff = event("c", 10.9, EventSeverity::kShutoff, EventKind::kShutoff);
  auto next = event("c", 11.2, EventSeverity::kWarning, EventKind::kDeadlineMissed, "mf/pose");
  EXPECT_TRUE(f.show(a));
  EXPECT_FALSE(f.show(b));
  EXPECT_FALSE(f.show(c));
  EXPECT_TRUE(f.show(other));
  EXPECT_TRUE(f.show(shutoff));
  EXPECT_TRUE(f.show(next));
  EXPECT_EQ(next.folded, 3) << "itself and the two folded in the second before";
  FollowFilter errors(EventSeverity::kError);
  auto warn = event("c", 12, EventSeverity::kWarning, EventKind::kModeChange);
  EXPECT_FALSE(errors.show(warn));
}

}  // namespace
}  // namespace mf::status
