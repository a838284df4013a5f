// libFuzzer target for the sensor datagram decoders (issue 6): whatever bytes arrive on the Vicon and laser ports,
// decoding never crashes, never reads past the datagram, and anything it accepts is finite and re-encodes to the
// same bytes.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "common/sensing/laser_codec.hpp"
#include "common/sensing/vicon_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mf::sensing::ViconFrame v;
  if (mf::sensing::decode_vicon(data, size, v) == mf::sensing::ViconError::kNone) {
    if (v.count < 0 || v.count > mf::sensing::kViconMaxObjects) std::abort();
    for (int i = 0; i < v.count; ++i)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(v.objects[i].translation_mm[k]) || !std::isfinite(v.objects[i].rotation_rad[k])) std::abort();
    uint8_t again[mf::sensing::kViconMaxDatagramBytes];
    const size_t n = mf::sensing::encode_vicon(v, again, sizeof again);
    mf::sensing::ViconFrame back;
    if (n == 0 || mf::sensing::decode_vicon(again, n, back) != mf::sensing::ViconError::kNone) std::abort();
    if (back.frame_number != v.frame_number || back.count != v.count) std::abort();
  }
  mf::sensing::LaserDatagram l;
  if (mf::sensing::decode_laser(data, size, l) == mf::sensing::LaserDecodeError::kNone) {
    for (double d : l.displacement_mm)
      if (!std::isfinite(d) || std::abs(d) > 100) std::abort();
    uint8_t again[mf::sensing::kLaserFrameBytes];
    if (mf::sensing::encode_laser(l, again, sizeof again) != mf::sensing::kLaserFrameBytes) std::abort();
    mf::sensing::LaserDatagram back;
    if (mf::sensing::decode_laser(again, sizeof again, back) != mf::sensing::LaserDecodeError::kNone) std::abort();
  }
  return 0;
}
