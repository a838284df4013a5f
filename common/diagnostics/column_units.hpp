#pragma once
// The unit of a recorded column, from the contract's naming (idl/: the unit is the name's suffix, and efforts,
// wrenches and velocities are Axis6 members whose unit the axis tells): "m", "rad", "A", "V", "ns", "N", "N*m",
// "m/s", "rad/s", ... or "" for a count, a flag or an id. Written beside each recording (the recorder's sidecar).
#include <string>

namespace mf::diagnostics {

std::string column_unit(const std::string& path);

}  // namespace mf::diagnostics
