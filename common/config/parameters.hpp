#pragma once
// Changing one numeric parameter of a running installation by its path in the schema
// ("planner.max_speed_m_per_s", "planner.ilc.kp.x"), checked against the same bounds as a file at load time.
#include <string>

#include "common/config/magfloor_config.pb.h"

namespace mf::config {

// Sets the parameter in `installation` and validates the result. Returns "" on success, else the reason (and
// `installation` is left as it was).
std::string set_parameter(Installation& installation, const std::string& path, double value);

// The parameter's value as an operator reads it, into `text`: "planner.max_speed_m_per_s = 0.5 m/s (min 0.01 m/s,
// max 5 m/s, default 0.5 m/s)". Returns "" on success, else why not (the same reasons as set_parameter).
std::string get_parameter(const Installation& installation, const std::string& path, std::string& text);

}  // namespace mf::config
