#include "common/sensing/vicon_codec.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace mf::sensing {
namespace {

// The wire is little-endian; so is every host MagFloor runs on (x86-64, aarch64).
static_assert(std::endian::native == std::endian::little, "the Vicon codec copies little-endian fields as they are");
template <class T>
T read(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class T>
void write(uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace

ViconError decode_vicon(const uint8_t* data, size_t size, ViconFrame& out) {
  if (size > kViconMaxDatagramBytes) return ViconError::kOversized;
  if (!data || size < kViconHeaderBytes) return ViconError::kEmpty;
  const uint32_t frame = read<uint32_t>(data);
  const int count = data[4];
  if (count > kViconMaxObjects) return ViconError::kTooManyItems;
  const size_t expected = kViconHeaderBytes + static_cast<size_t>(count) * kViconItemBytes;
  if (size < expected) return ViconError::kTruncated;
  if (size > expected) return ViconError::kTrailingBytes;
  for (int i = 0; i < count; ++i) {
    const uint8_t* item = data + kViconHeaderBytes + static_cast<size_t>(i) * kViconItemBytes;
    if (item[0] != 0) return ViconError::kUnknownItemType;
    if (read<uint16_t>(item + 1) != kViconItemDataBytes) return ViconError::kBadItemSize;
    ViconObject& o = out.objects[i];
    const char* name = reinterpret_cast<const char*>(item + 3);
    size_t len = 0;
    while (len < kViconNameBytes && name[len] != '\0') {
      const unsigned char c = static_cast<unsigned char>(name[len]);
      if (c < 0x20 || c > 0x7e) return ViconError::kUnterminatedName;
      ++len;
    }
    std::memcpy(o.name.data(), name, len);
    o.name[len] = '\0';
    for (int k = 0; k < 3; ++k) {
      o.translation_mm[k] = read<double>(item + 27 + 8 * k);
      o.rotation_rad[k] = read<double>(item + 51 + 8 * k);
      if (!std::isfinite(o.translation_mm[k]) || !std::isfinite(o.rotation_rad[k])) return ViconError::kNonFinite;
    }
  }
  out.frame_number = frame;
  out.count = count;
  return ViconError::kNone;
}

size_t encode_vicon(const ViconFrame& f, uint8_t* buffer, size_t capacity) {
  if (f.count < 0 || f.count > kViconMaxObjects) return 0;
  const size_t size = kViconHeaderBytes + static_cast<size_t>(f.count) * kViconItemBytes;
  if (size > capacity) return 0;
  write<uint32_t>(buffer, f.frame_number);
  buffer[4] = static_cast<uint8_t>(f.count);
  for (int i = 0; i < f.count; ++i) {
    uint8_t* item = buffer + kViconHeaderBytes + static_cast<size_t>(i) * kViconItemBytes;
    const ViconObject& o = f.objects[i];
    item[0] = 0;
    write<uint16_t>(item + 1, static_cast<uint16_t>(kViconItemDataBytes));
    std::memset(item + 3, 0, kViconNameBytes);
    std::memcpy(item + 3, o.name.data(), strnlen(o.name.data(), kViconNameBytes));
    for (int k = 0; k < 3; ++k) {
      write<double>(item + 27 + 8 * k, o.translation_mm[k]);
      write<double>(item + 51 + 8 * k, o.rotation_rad[k]);
    }
  }
  return size;
}

const char* vicon_error_name(ViconError e) {
  switch (e) {
    case ViconError::kNone: return "ok";
    case ViconError::kEmpty: return "shorter than the 5-byte header";
    case ViconError::kOversized: return "longer than 1024 bytes";
    case ViconError::kTruncated: return "shorter than its item count says";
    case ViconError::kTrailingBytes: return "longer than its item count says";
    case ViconError::kTooManyItems: return "more items than fit a datagram";
    case ViconError::kUnknownItemType: return "an item that is not an object (id != 0)";
    case ViconError::kBadItemSize: return "an item data size other than 72";
    case ViconError::kUnterminatedName: return "an object name with a non-printable byte";
    case ViconError::kNonFinite: return "a non-finite translation or rotation";
  }
  return "?";
}

}  // namespace mf::sensing
