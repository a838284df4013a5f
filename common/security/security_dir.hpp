#pragma once
// Which security directory a participant of an installation uses (issue 20), so that every service and tool decides
// it alike.
#include <string>

#include "common/config/magfloor_config.pb.h"

namespace mf::security {

// `given` (a --security-dir, or a tool's $MAGFLOOR_SECURITY_DIR) when not empty; else network.security.dir when
// network.security.enabled, relative to the installation file's directory; else "" (security off). Throws
// SecurityError when security is enabled with no directory.
std::string security_dir_for(const mf::config::Installation& installation, const std::string& installation_file,
                             const std::string& given);

}  // namespace mf::security
