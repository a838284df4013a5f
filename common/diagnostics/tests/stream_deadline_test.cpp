#include <gtest/gtest.h>

#include "common/diagnostics/stream_deadline.hpp"

namespace mf::diagnostics {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(StreamDeadline, NothingIsMissedBeforeTheFirstSample) {
  StreamDeadline d(5 * kMs);
  EXPECT_EQ(d.check(100 * kMs), 0u);
  EXPECT_EQ(d.missed(), 0u);
}

TEST(StreamDeadline, OneMissPerDeadlinePeriodWithoutASampleCountedOnce) {
  StreamDeadline d(5 * kMs);
  for (int64_t t = 1; t <= 20; ++t) {  // 1 kHz: never late
    d.sample(t * kMs);
    EXPECT_EQ(d.check(t * kMs + kMs / 2), 0u);
  }
  EXPECT_EQ(d.check(24 * kMs), 0u);   // 4 ms since the last: not yet
  EXPECT_EQ(d.check(25 * kMs), 1u);   // 5 ms: the first miss, at once
  EXPECT_EQ(d.check(26 * kMs), 0u);   // checked again: the same miss is not counted twice
  EXPECT_EQ(d.check(41 * kMs), 3u);   // 21 ms: four periods in all
  EXPECT_EQ(d.missed(), 4u);
  d.sample(42 * kMs);                 // the stream comes back
  EXPECT_EQ(d.check(46 * kMs), 0u);
  EXPECT_EQ(d.check(47 * kMs), 1u);
  EXPECT_EQ(d.missed(), 5u);
}

TEST(StreamDeadline, NoDeadlineMissesNothing) {
  StreamDeadline d(0);
  d.sample(kMs);
  EXPECT_EQ(d.check(1000 * kMs), 0u);
}

}  // namespace
}  // namespace mf::diagnostics
