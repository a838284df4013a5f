#pragma once
// The laser controller's UDP frame (docs/laser-format.md): little-endian, packed, 92 bytes.
//   0  char[4]  magic "MFLS"
//   4  uint8    version (1)
//   5  uint8    head count (8)
//   6  uint16   rig id
//   8  uint32   frame counter (+1 per 2 ms controller cycle)
//  12  uint64   controller timestamp, ns (its own clock; informational)
//  20  8 x { float64 displacement in mm (positive: closer than the reference distance), uint8 status }
// Status: 0 valid, 1 out of range, 2 no signal (obstructed), 3 head error. A status other than 0 carries a
// displacement of 0 and means "no reading". Decoding checks every length and value and allocates nothing.
#include <array>
#include <cstddef>
#include <cstdint>

namespace mf::sensing {

inline constexpr size_t kLaserFrameBytes = 92;
inline constexpr uint8_t kLaserFormatVersion = 1;

enum class LaserHeadStatus : uint8_t { kValid = 0, kOutOfRange = 1, kNoSignal = 2, kHeadError = 3 };

struct LaserDatagram {
  uint16_t rig_id = 0;
  uint32_t frame_number = 0;
  uint64_t timestamp_ns = 0;
  std::array<double, 8> displacement_mm{};
  std::array<LaserHeadStatus, 8> status{};
};

enum class LaserDecodeError { kNone, kWrongSize, kBadMagic, kBadVersion, kBadHeadCount, kBadStatus, kNonFinite, kImplausible };
const char* laser_decode_error_name(LaserDecodeError e);

LaserDecodeError decode_laser(const uint8_t* data, size_t size, LaserDatagram& out);
size_t encode_laser(const LaserDatagram& in, uint8_t* buffer, size_t capacity);

}  // namespace mf::sensing
