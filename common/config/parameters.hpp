#pragma once
// Changing one numeric parameter of a running installation by its path in the schema
// ("planner.max_speed_m_per_s", "planner.ilc.kp.x"), checked against the same bounds as a file at load time.
#include <string>

#include "common/config/magfloor_config.pb.h"

namespace mf::config {

// Sets the parameter in `installation` and validates the result. Returns "" on success, else the reason (and
// `installation` is left as it was).
std::string set_parameter(Installation& installation, const std::string& path, double value);

}  // namespace mf::config
