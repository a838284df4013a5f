#include <gtest/gtest.h>

#include "common/diagnostics/topic_health.hpp"

namespace mf::diagnostics {
namespace {

TEST(TopicHealth, ParsesTheTableRates) {
  EXPECT_EQ(expected_rate_hz("1 kHz"), 1000);
  EXPECT_EQ(expected_rate_hz("500 Hz"), 500);
  EXPECT_EQ(expected_rate_hz("sensor rate (1 kHz / 500 Hz)"), 500);
  EXPECT_EQ(expected_rate_hz("2.5 kHz"), 2500);
  EXPECT_EQ(expected_rate_hz("on change"), 0);
}

TopicObservation flowing(double rate_hz, double age_s, size_t instances = 1) {
  TopicObservation o;
  o.writers = 1;
  o.stream.received = 5000;
  o.stream.rate_hz = rate_hz;
  o.stream.age_s = age_s;
  o.stream.instances = instances;
  return o;
}

const TopicExpectation kPose{"mf/pose", "pose-fusion", 1000, 0.010};

TEST(TopicHealth, FlowingAtRateIsOk) {
  EXPECT_EQ(judge_topic(kPose, flowing(998, 0.001)).state, TopicState::kOk);
  // A keyed topic's rate is per instance: 8 sections at 1 kHz are 8 kHz in all.
  EXPECT_EQ(judge_topic(kPose, flowing(8000, 0.001, 8)).state, TopicState::kOk);
  EXPECT_EQ(judge_topic(kPose, flowing(4000, 0.001, 8)).state, TopicState::kRateLow);
}

TEST(TopicHealth, FlagsTimeoutAfterTwoDeadlines) {
  EXPECT_EQ(judge_topic(kPose, flowing(990, 0.019)).state, TopicState::kOk);
  const auto v = judge_topic(kPose, flowing(990, 0.021));
  EXPECT_EQ(v.state, TopicState::kTimedOut);
  EXPECT_NE(v.reason.find("timeout 20 ms"), std::string::npos) << v.reason;
}

TEST(TopicHealth, NoWriterAndNotReceived) {
  TopicObservation none;
  EXPECT_EQ(judge_topic(kPose, none).state, TopicState::kNoWriter);
  EXPECT_NE(judge_topic(kPose, none).reason.find("pose-fusion"), std::string::npos);
  none.writers = 1;
  EXPECT_EQ(judge_topic(kPose, none).state, TopicState::kNotReceived);
  const TopicExpectation events{"mf/events", "all", 0, 0};
  EXPECT_EQ(judge_topic(events, TopicObservation{}).state, TopicState::kIdle);
  EXPECT_FALSE(judge_topic(events, TopicObservation{}).flagged());
}

TEST(TopicHealth, RateLowNamesTheNumbers) {
  const auto v = judge_topic(kPose, flowing(500, 0.002));
  EXPECT_EQ(v.state, TopicState::kRateLow);
  EXPECT_EQ(v.reason, "500.0 Hz per instance, expected 1000 Hz");
}

}  // namespace
}  // namespace mf::diagnostics
