#pragma once
#include <cstdint>

namespace mf::config {
// Must equal mf::msg::MAX_COILS_PER_SECTION / MAX_DRIVES_PER_SECTION in idl/common.idl (a test checks it).
inline constexpr uint32_t kMaxCoilsPerSection = 128;
inline constexpr uint32_t kMaxDrivesPerSection = 64;
}  // namespace mf::config
