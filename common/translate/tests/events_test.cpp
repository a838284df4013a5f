#include <gtest/gtest.h>

#include "common/translate/events.hpp"
#include "common/translate/text.hpp"

namespace mf::translate {
namespace {

TEST(EventTranslation, RoundTripsEveryField) {
  mf::dds::EventRecord r;
  r.severity = mf::dds::EventSeverity::kShutoff;
  r.kind = mf::dds::EventKind::kDeadlineMissed;
  r.topic = "mf/coil_targets";
  r.text = "no sample";
  r.count = 7;
  r.mover_id = 2;
  r.section_id = 5;
  r.measured_ns = 123;
  const auto msg = to_msg(r, "amplifier/5", 456);
  EXPECT_EQ(msg.source(), "amplifier/5");
  EXPECT_EQ(msg.stamp().published_ns(), 456);
  EXPECT_EQ(msg.kind(), mf::msg::EVENT_DEADLINE_MISSED);
  const auto back = from_msg(msg);
  EXPECT_EQ(back.severity, r.severity);
  EXPECT_EQ(back.kind, r.kind);
  EXPECT_EQ(back.topic, r.topic);
  EXPECT_EQ(back.text, r.text);
  EXPECT_EQ(back.count, r.count);
  EXPECT_EQ(back.mover_id, r.mover_id);
  EXPECT_EQ(back.section_id, r.section_id);
  EXPECT_EQ(back.measured_ns, 123);
}

TEST(EventTranslation, MissingMeasuredTimeBecomesThePublishTime) {
  const auto msg = to_msg(mf::dds::EventRecord{}, "x", 99);
  EXPECT_EQ(msg.stamp().measured_ns(), 99);
}

TEST(EventTranslation, LongTextIsCutToTheIdlBoundOnACharacterBoundary) {
  std::string text(255, 'a');
  text += "\xc3\xa9";  // a two-byte character straddling the 256 bound
  const auto msg = to_msg(mf::dds::EventRecord{mf::dds::EventSeverity::kInfo, mf::dds::EventKind::kGeneric, "", text},
                          "x", 1);
  EXPECT_EQ(msg.text(), std::string(255, 'a'));
  EXPECT_EQ(bounded("abc", 2), "ab");
}

}  // namespace
}  // namespace mf::translate
