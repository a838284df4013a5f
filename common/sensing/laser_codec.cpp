#include "common/sensing/laser_codec.hpp"

#include <cmath>
#include <cstring>

namespace mf::sensing {
namespace {

template <class T>
T read_le(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // the wire is little-endian, as is every host MagFloor runs on
  return v;
}
template <class T>
void write_le(uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

constexpr size_t kHeadBytes = 9;
constexpr size_t kHeadsAt = 20;
constexpr double kMaxDisplacementMm = 100;  // beyond every Keyence range used (+-40 mm)

}  // namespace

const char* laser_decode_error_name(LaserDecodeError e) {
  switch (e) {
    case LaserDecodeError::kNone: return "none";
    case LaserDecodeError::kWrongSize: return "wrong size (a laser frame is 92 bytes)";
    case LaserDecodeError::kBadMagic: return "bad magic (not MFLS)";
    case LaserDecodeError::kBadVersion: return "unknown format version";
    case LaserDecodeError::kBadHeadCount: return "head count is not 8";
    case LaserDecodeError::kBadStatus: return "unknown head status";
    case LaserDecodeError::kNonFinite: return "a displacement is NaN or infinite";
    case LaserDecodeError::kImplausible: return "a displacement beyond 100 mm";
  }
  return "?";
}

LaserDecodeError decode_laser(const uint8_t* d, size_t size, LaserDatagram& out) {
  if (size != kLaserFrameBytes) return LaserDecodeError::kWrongSize;
  if (std::memcmp(d, "MFLS", 4) != 0) return LaserDecodeError::kBadMagic;
  if (d[4] != kLaserFormatVersion) return LaserDecodeError::kBadVersion;
  if (d[5] != 8) return LaserDecodeError::kBadHeadCount;
  LaserDatagram f;
  f.rig_id = read_le<uint16_t>(d + 6);
  f.frame_number = read_le<uint32_t>(d + 8);
  f.timestamp_ns = read_le<uint64_t>(d + 12);
  for (int k = 0; k < 8; ++k) {
    const uint8_t* h = d + kHeadsAt + k * kHeadBytes;
    const double mm = read_le<double>(h);
    const uint8_t st = h[8];
    if (st > 3) return LaserDecodeError::kBadStatus;
    if (!std::isfinite(mm)) return LaserDecodeError::kNonFinite;
    if (std::abs(mm) > kMaxDisplacementMm) return LaserDecodeError::kImplausible;
    f.displacement_mm[k] = mm;
    f.status[k] = static_cast<LaserHeadStatus>(st);
  }
  out = f;
  return LaserDecodeError::kNone;
}

size_t encode_laser(const LaserDatagram& f, uint8_t* b, size_t capacity) {
  if (capacity < kLaserFrameBytes) return 0;
  std::memcpy(b, "MFLS", 4);
  b[4] = kLaserFormatVersion;
  b[5] = 8;
  write_le<uint16_t>(b + 6, f.rig_id);
  write_le<uint32_t>(b + 8, f.frame_number);
  write_le<uint64_t>(b + 12, f.timestamp_ns);
  for (int k = 0; k < 8; ++k) {
    uint8_t* h = b + kHeadsAt + k * kHeadBytes;
    const bool ok = f.status[k] == LaserHeadStatus::kValid;
    write_le<double>(h, ok ? f.displacement_mm[k] : 0.0);
    h[8] = static_cast<uint8_t>(f.status[k]);
  }
  return kLaserFrameBytes;
}

}  // namespace mf::sensing
