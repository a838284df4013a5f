#include "common/security/security_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/security/security_error.hpp"

namespace mf::security {
namespace {

mf::config::Installation with_security(bool enabled, const std::string& dir) {
  mf::config::Installation inst;
  inst.mutable_network()->mutable_security()->set_enabled(enabled);
  inst.mutable_network()->mutable_security()->set_dir(dir);
  return inst;
}

TEST(SecurityDir, OffUnlessEnabledOrGiven) {
  EXPECT_EQ(security_dir_for(mf::config::Installation{}, "/etc/magfloor/floor.textproto", ""), "");
  EXPECT_EQ(security_dir_for(with_security(false, "/etc/magfloor/security"), "/etc/magfloor/f.textproto", ""), "");
}

TEST(SecurityDir, AGivenDirectoryWins) {
  EXPECT_EQ(security_dir_for(with_security(true, "/a"), "/etc/f.textproto", "/b"), "/b");
  EXPECT_EQ(security_dir_for(mf::config::Installation{}, "/etc/f.textproto", "rel"),
            (std::filesystem::current_path() / "rel").string());
}

TEST(SecurityDir, RelativeToTheInstallationFile) {
  EXPECT_EQ(security_dir_for(with_security(true, "security"), "/opt/magfloor/deploy/config/floor.textproto", ""),
            "/opt/magfloor/deploy/config/security");
  EXPECT_EQ(security_dir_for(with_security(true, "../../security"), "/opt/magfloor/deploy/config/f.textproto", ""),
            "/opt/magfloor/security");
  EXPECT_EQ(security_dir_for(with_security(true, "/etc/magfloor/security"), "/x/f.textproto", ""),
            "/etc/magfloor/security");
}

TEST(SecurityDir, EnabledWithoutADirectoryIsRefused) {
  try {
    security_dir_for(with_security(true, ""), "/etc/magfloor/floor.textproto", "");
    FAIL() << "taken";
  } catch (const SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("/etc/magfloor/floor.textproto: network.security.enabled is true but "
                                         "network.security.dir is empty"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mf::security
