#include "common/sensing/laser_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace mf::sensing {
namespace {

LaserDatagram sample() {
  LaserDatagram f;
  f.rig_id = 3;
  f.frame_number = 0xDEADBEEF;
  f.timestamp_ns = 123456789012345ull;
  for (int k = 0; k < 8; ++k) f.displacement_mm[k] = 0.125 * (k - 4);
  f.status[5] = LaserHeadStatus::kNoSignal;
  return f;
}

TEST(LaserCodec, RoundTripAndTheDocumentedLayout) {
  uint8_t buf[128];
  const LaserDatagram f = sample();
  ASSERT_EQ(encode_laser(f, buf, sizeof buf), kLaserFrameBytes);
  EXPECT_EQ(std::memcmp(buf, "MFLS", 4), 0);
  EXPECT_EQ(buf[4], 1);
  EXPECT_EQ(buf[5], 8);
  EXPECT_EQ(buf[6], 3);    // rig id, little-endian
  EXPECT_EQ(buf[8], 0xEF);  // frame counter's low byte first
  double head2;
  std::memcpy(&head2, buf + 20 + 9 * 2, 8);
  EXPECT_EQ(head2, -0.25);
  EXPECT_EQ(buf[20 + 9 * 5 + 8], 2);  // status of head 6
  LaserDatagram back;
  ASSERT_EQ(decode_laser(buf, kLaserFrameBytes, back), LaserDecodeError::kNone);
  EXPECT_EQ(back.frame_number, f.frame_number);
  EXPECT_EQ(back.timestamp_ns, f.timestamp_ns);
  EXPECT_EQ(back.displacement_mm[7], f.displacement_mm[7]);
  EXPECT_EQ(back.displacement_mm[5], 0.0);  // not valid: no value
  EXPECT_EQ(back.status[5], LaserHeadStatus::kNoSignal);
}

TEST(LaserCodec, EveryMalformedFrameIsRefusedWithItsReason) {
  uint8_t good[128];
  encode_laser(sample(), good, sizeof good);
  LaserDatagram out;
  ASSERT_EQ(decode_laser(good, kLaserFrameBytes, out), LaserDecodeError::kNone);
  for (size_t n = 0; n < kLaserFrameBytes; ++n) EXPECT_EQ(decode_laser(good, n, out), LaserDecodeError::kWrongSize) << n;
  EXPECT_EQ(decode_laser(good, kLaserFrameBytes + 1, out), LaserDecodeError::kWrongSize);
  auto with = [&](size_t at, uint8_t value) {
    uint8_t b[128];
    std::memcpy(b, good, sizeof b);
    b[at] = value;
    return decode_laser(b, kLaserFrameBytes, out);
  };
  EXPECT_EQ(with(0, 'X'), LaserDecodeError::kBadMagic);
  EXPECT_EQ(with(4, 2), LaserDecodeError::kBadVersion);
  EXPECT_EQ(with(5, 7), LaserDecodeError::kBadHeadCount);
  EXPECT_EQ(with(20 + 8, 9), LaserDecodeError::kBadStatus);
  uint8_t b[128];
  std::memcpy(b, good, sizeof b);
  const double nan = std::nan("");
  std::memcpy(b + 20 + 9, &nan, 8);
  EXPECT_EQ(decode_laser(b, kLaserFrameBytes, out), LaserDecodeError::kNonFinite);
  const double far = 250.0;
  std::memcpy(b + 20 + 9, &far, 8);
  EXPECT_EQ(decode_laser(b, kLaserFrameBytes, out), LaserDecodeError::kImplausible);
  EXPECT_EQ(out.frame_number, 0xDEADBEEFu);  // a refused frame leaves the output untouched (from the good decode)
}

}  // namespace
}  // namespace mf::sensing
