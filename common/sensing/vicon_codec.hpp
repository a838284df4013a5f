#pragma once
// Vicon Tracker's UDP object stream, as public parsers read it: little-endian and packed. A 5-byte header (uint32
// frame number, uint8 items in the block), then per item 75 bytes: uint8 item id (0 = object), uint16 item data
// size (72), a 24-byte NUL-padded object name, translation x, y, z as float64 in mm, rotation x, y, z as float64
// in radians (XYZ Euler, R = Rx Ry Rz). Items are unaligned from the second on; a datagram is at most 1024 bytes
// (so 13 objects). The decoder checks every length and value and allocates nothing; the encoder is what the
// simulator and the tests send.
#include <array>
#include <cstddef>
#include <cstdint>

namespace mf::sensing {

inline constexpr size_t kViconHeaderBytes = 5;
inline constexpr size_t kViconItemBytes = 75;
inline constexpr size_t kViconItemDataBytes = 72;
inline constexpr size_t kViconNameBytes = 24;
inline constexpr size_t kViconMaxDatagramBytes = 1024;
inline constexpr int kViconMaxObjects = static_cast<int>((kViconMaxDatagramBytes - kViconHeaderBytes) / kViconItemBytes);

struct ViconObject {
  std::array<char, kViconNameBytes + 1> name{};  // NUL-terminated
  double translation_mm[3] = {0, 0, 0};
  double rotation_rad[3] = {0, 0, 0};
};

struct ViconFrame {
  uint32_t frame_number = 0;
  int count = 0;
  std::array<ViconObject, kViconMaxObjects> objects{};
};

enum class ViconError {
  kNone,
  kEmpty,             // fewer bytes than the header
  kOversized,         // more than 1024 bytes
  kTruncated,         // fewer bytes than the item count promises
  kTrailingBytes,     // more bytes than the item count accounts for
  kTooManyItems,      // more items than fit a datagram
  kUnknownItemType,   // an item id other than 0 (object)
  kBadItemSize,       // an item data size other than 72
  kUnterminatedName,  // a byte in the name that is not printable ASCII before its NUL (or its 24th byte)
  kNonFinite,         // a NaN or infinite translation or rotation
};

ViconError decode_vicon(const uint8_t* data, size_t size, ViconFrame& out);
// Returns the datagram's length, or 0 if it does not fit `capacity` or has too many objects.
size_t encode_vicon(const ViconFrame& frame, uint8_t* buffer, size_t capacity);
const char* vicon_error_name(ViconError error);

}  // namespace mf::sensing
