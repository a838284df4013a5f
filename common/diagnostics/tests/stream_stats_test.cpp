#include <gtest/gtest.h>

#include "common/diagnostics/stream_stats.hpp"

namespace mf::diagnostics {
namespace {

constexpr std::array<uint8_t, 16> kWriterA{1};
constexpr std::array<uint8_t, 16> kWriterB{2};
constexpr std::array<uint8_t, 16> kKey0{0};
constexpr std::array<uint8_t, 16> kKey1{1};

TEST(StreamStats, MeasuresRateOverTheWindow) {
  StreamStats s(1.0);
  int64_t t = 0;
  for (uint64_t i = 1; i <= 3000; ++i, t += 1'000'000) s.on_sample(t, t, kWriterA, i, kKey0);  // 1 kHz for 3 s
  const auto snap = s.snapshot(t - 1'000'000);
  EXPECT_NEAR(snap.rate_hz, 1000.0, 1.0);
  EXPECT_EQ(snap.received, 3000u);
  EXPECT_EQ(snap.lost, 0u);
  EXPECT_EQ(snap.instances, 1u);
}

TEST(StreamStats, RateFallsWhenTheStreamStopsAndAgeGrows) {
  StreamStats s(1.0);
  for (uint64_t i = 1; i <= 1000; ++i) {
    const auto t = static_cast<int64_t>(i) * 1'000'000;
    s.on_sample(t, t, kWriterA, i, kKey0);
  }
  const auto later = s.snapshot(1'500'000'000);
  EXPECT_NEAR(later.age_s, 0.5, 1e-9);
  EXPECT_LT(later.rate_hz, 600.0);
  EXPECT_EQ(s.snapshot(3'000'000'000).rate_hz, 0.0);
}

TEST(StreamStats, CountsSequenceGapsPerWriterAndInstances) {
  StreamStats s(1.0);
  s.on_sample(1, 1, kWriterA, 1, kKey0);
  s.on_sample(2, 2, kWriterB, 7, kKey1);
  s.on_sample(3, 3, kWriterA, 4, kKey0);  // 2 and 3 missing
  s.on_sample(4, 4, kWriterB, 8, kKey1);
  s.on_sample(5, 5, kWriterA, 3, kKey0);  // late, not a gap
  const auto snap = s.snapshot(5);
  EXPECT_EQ(snap.lost, 2u);
  EXPECT_EQ(snap.instances, 2u);
  EXPECT_EQ(snap.writers_seen, 2u);
}

TEST(StreamStats, RateIsTheWritersEvenWhenThisReaderMissesSamples) {
  StreamStats s(1.0);
  // The writer writes at 1 kHz; this reader gets only every 7th sample.
  for (uint64_t i = 1; i <= 3000; ++i)
    if (i % 7 == 0) s.on_sample(static_cast<int64_t>(i) * 1'000'000, static_cast<int64_t>(i) * 1'000'000, kWriterA, i, kKey0);
  const auto snap = s.snapshot(2'999'000'000);
  EXPECT_NEAR(snap.rate_hz, 1000.0, 10.0);
  EXPECT_EQ(snap.lost, 3000u / 7 * 6 - 6 + 1 - 1);
}

TEST(StreamStats, RatesOfSeveralWritersAdd) {
  StreamStats s(1.0);
  for (uint64_t i = 1; i <= 2000; ++i) {
    s.on_sample(static_cast<int64_t>(i) * 1'000'000, static_cast<int64_t>(i) * 1'000'000, kWriterA, i, kKey0);
    if (i % 2 == 0) s.on_sample(static_cast<int64_t>(i) * 1'000'000, static_cast<int64_t>(i) * 1'000'000, kWriterB, i / 2, kKey1);
  }
  EXPECT_NEAR(s.snapshot(2'000'000'000).rate_hz, 1500.0, 5.0);
}

TEST(StreamStats, RateComesFromTheWritersClockNotFromLateArrivals) {
  StreamStats s(1.0);
  // Written at 1 kHz, received in bursts of 50 every 50 ms (a reader thread that runs late).
  for (uint64_t i = 1; i <= 2000; ++i) {
    const int64_t written = static_cast<int64_t>(i) * 1'000'000;
    const int64_t received = static_cast<int64_t>((i + 49) / 50 * 50) * 1'000'000;
    s.on_sample(received, written, kWriterA, i, kKey0);
  }
  EXPECT_NEAR(s.snapshot(2'000'000'000).rate_hz, 1000.0, 5.0);
}

TEST(StreamStats, NothingSeenYet) {
  StreamStats s;
  const auto snap = s.snapshot(100);
  EXPECT_EQ(snap.age_s, -1);
  EXPECT_EQ(snap.rate_hz, 0);
}

}  // namespace
}  // namespace mf::diagnostics
