#pragma once
// PoseFusion's settings from an installation: which sensors it has, their periods, the stale limit (§3.4.2) and,
// with lasers, the rig with its calibrated frame pose (§5.4; the calibration file when one is configured).
#include "common/config/magfloor_config.pb.h"
#include "common/sensing/pose_fusion.hpp"

namespace mf::sensing {

// Throws std::runtime_error when the configured calibration file cannot be read.
FusionSettings fusion_settings(const mf::config::Installation& inst);

}  // namespace mf::sensing
