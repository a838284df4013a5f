#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "common/sensing/vicon_codec.hpp"

namespace mf::sensing {
namespace {

ViconFrame two_objects() {
  ViconFrame f;
  f.frame_number = 123456789;
  f.count = 2;
  std::strcpy(f.objects[0].name.data(), "mover0");
  std::strcpy(f.objects[1].name.data(), "a_24_character_long_name");  // exactly 24: no NUL on the wire
  for (int k = 0; k < 3; ++k) {
    f.objects[0].translation_mm[k] = 10.5 * (k + 1);
    f.objects[0].rotation_rad[k] = -0.001 * (k + 1);
    f.objects[1].translation_mm[k] = -1e3 * k;
    f.objects[1].rotation_rad[k] = 3.0;
  }
  return f;
}

std::vector<uint8_t> encoded(const ViconFrame& f) {
  std::vector<uint8_t> buf(kViconMaxDatagramBytes);
  buf.resize(encode_vicon(f, buf.data(), buf.size()));
  return buf;
}

TEST(ViconCodec, LayoutIsTheDocumentedOne) {
  const auto d = encoded(two_objects());
  ASSERT_EQ(d.size(), 5u + 2 * 75u);
  uint32_t frame;
  std::memcpy(&frame, d.data(), 4);
  EXPECT_EQ(frame, 123456789u);  // little-endian on the wire, as on this host
  EXPECT_EQ(d[0], 0x15);         // 123456789 = 0x075BCD15
  EXPECT_EQ(d[4], 2);
  EXPECT_EQ(d[5], 0);             // item id: object
  EXPECT_EQ(d[6], 72);            // item data size, low byte
  EXPECT_EQ(d[7], 0);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(d.data() + 8)), "mover0");
  double x;
  std::memcpy(&x, d.data() + 5 + 27, 8);
  EXPECT_EQ(x, 10.5);
}

TEST(ViconCodec, RoundTripsExactly) {
  const ViconFrame f = two_objects();
  const auto d = encoded(f);
  ViconFrame back;
  ASSERT_EQ(decode_vicon(d.data(), d.size(), back), ViconError::kNone);
  EXPECT_EQ(back.frame_number, f.frame_number);
  ASSERT_EQ(back.count, 2);
  EXPECT_STREQ(back.objects[1].name.data(), "a_24_character_long_name");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.objects[0].translation_mm[k], f.objects[0].translation_mm[k]);
    EXPECT_EQ(back.objects[1].rotation_rad[k], f.objects[1].rotation_rad[k]);
  }
}

TEST(ViconCodec, EveryTruncationIsRefused) {
  const auto d = encoded(two_objects());
  ViconFrame out;
  for (size_t n = 0; n < d.size(); ++n) {
    const ViconError e = decode_vicon(d.data(), n, out);
    EXPECT_EQ(e, n < 5 ? ViconError::kEmpty : ViconError::kTruncated) << n;
  }
}

TEST(ViconCodec, LiesAndBadValuesAreRefusedWithTheirReason) {
  ViconFrame out;
  auto d = encoded(two_objects());
  auto with = [&](auto change) {
    auto copy = d;
    change(copy);
    return decode_vicon(copy.data(), copy.size(), out);
  };
  EXPECT_EQ(with([](auto& b) { b[4] = 3; }), ViconError::kTruncated);                 // count says more
  EXPECT_EQ(with([](auto& b) { b[4] = 1; }), ViconError::kTrailingBytes);             // count says fewer
  EXPECT_EQ(with([](auto& b) { b[4] = 200; }), ViconError::kTooManyItems);
  EXPECT_EQ(with([](auto& b) { b[5] = 1; }), ViconError::kUnknownItemType);
  EXPECT_EQ(with([](auto& b) { b[6] = 71; }), ViconError::kBadItemSize);
  EXPECT_EQ(with([](auto& b) { b[9] = 0x07; }), ViconError::kUnterminatedName);
  EXPECT_EQ(with([](auto& b) {
              const double nan = std::nan("");
              std::memcpy(b.data() + 5 + 75 + 51, &nan, 8);
            }),
            ViconError::kNonFinite);
  std::vector<uint8_t> big(1025, 0);
  EXPECT_EQ(decode_vicon(big.data(), big.size(), out), ViconError::kOversized);
  EXPECT_STREQ(vicon_error_name(ViconError::kTruncated), "shorter than its item count says");
}

TEST(ViconCodec, ThirteenObjectsFitOneDatagramAndFourteenDoNot) {
  ViconFrame f;
  f.count = kViconMaxObjects;
  EXPECT_EQ(kViconMaxObjects, 13);
  std::vector<uint8_t> buf(kViconMaxDatagramBytes);
  EXPECT_EQ(encode_vicon(f, buf.data(), buf.size()), 5u + 13 * 75u);
  f.count = 14;
  EXPECT_EQ(encode_vicon(f, buf.data(), buf.size()), 0u);
}

}  // namespace
}  // namespace mf::sensing
