#include "common/security/security_dir.hpp"

#include <filesystem>

#include "common/security/security_error.hpp"

namespace mf::security {

std::string security_dir_for(const mf::config::Installation& installation, const std::string& installation_file,
                             const std::string& given) {
  if (!given.empty()) return std::filesystem::absolute(given).string();
  const auto& security = installation.network().security();
  if (!security.enabled()) return "";
  if (security.dir().empty())
    throw SecurityError(installation_file + ": network.security.enabled is true but network.security.dir is empty " +
                        "(the directory `./magfloor certs init --out DIR` made, or --security-dir DIR)");
  const std::filesystem::path dir(security.dir());
  if (dir.is_absolute()) return dir.string();
  return (std::filesystem::absolute(installation_file).parent_path() / dir).lexically_normal().string();
}

}  // namespace mf::security
