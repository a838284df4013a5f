// Real identities, made by tools/security/magfloor-certs with Debian's openssl in a temporary directory, checked as a
// participant checks its own at start; each broken one must be refused with its file and its reason.
#include "common/security/identity_check.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace mf::security {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command) {
  const std::string full =
      "MAGFLOOR_BIN_DIR=" MAGFLOOR_BIN_DIR " " MAGFLOOR_SOURCE_ROOT "/tools/security/magfloor-certs " + command + " 2>&1";
  FILE* pipe = ::popen(full.c_str(), "r");
  std::string out;
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pipe ? ::pclose(pipe) : -1;
  EXPECT_EQ(status, 0) << full << "\n" << out;
  return out;
}

class IdentityCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("mf_security_" + std::to_string(::getpid())));
    run("init --out " + dir_->string() + " --installation prototype64-camera");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static std::string dir() { return dir_->string(); }
  static int64_t now() { return static_cast<int64_t>(std::time(nullptr)); }
  // The reason verify_identity gives, or "" if it accepts.
  static std::string refusal_of(const SecurityFiles& f, const std::string& identity) {
    try {
      verify_identity(f, identity, now());
      return "";
    } catch (const SecurityError& e) {
      return e.what();
    }
  }
  static inline fs::path* dir_ = nullptr;
};

TEST_F(IdentityCheck, EveryIdentityOfTheInstallationVerifies) {
  for (const char* id : {"supervisor", "sim", "camera-gw", "pose-fusion", "controller/0", "planner/0", "amplifier/0",
                         "magfloorctl", "spy", "recorder"}) {
    EXPECT_EQ(refusal_of(files_in(dir(), id), id), "") << id;
  }
  const auto grant = verify_identity(files_in(dir(), "controller/0"), "controller/0", now());
  EXPECT_TRUE(grant.may_publish("mf/coil_targets"));
  EXPECT_FALSE(grant.may_publish("mf/sim/truth"));
  EXPECT_TRUE(grant.may_subscribe("mf/pose"));
  EXPECT_EQ(refusal(grant, "mf/coil_targets", true, "p.p7s"), "");
  EXPECT_NE(refusal(grant, "mf/sim/truth", true, "p.p7s").find("does not let controller/0 publish mf/sim/truth"),
            std::string::npos);
}

TEST_F(IdentityCheck, KeysAreTheOwnersAlone) {
  struct stat st{};
  ASSERT_EQ(::stat(files_in(dir(), "amplifier/0").private_key.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat((dir() + "/ca/identity_ca.key").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST_F(IdentityCheck, ATamperedPermissionsFileIsRefused) {
  const std::string tampered = dir() + "/permissions_tampered.p7s";
  std::ifstream in(dir() + "/permissions.p7s");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find("<subscribe>");
  ASSERT_NE(at, std::string::npos);
  s.replace(at, 11, "<publish>  ");  // a grant widened by hand, signature left as it was
  std::ofstream(tampered) << s;
  SecurityFiles f = files_in(dir(), "spy");
  f.permissions = tampered;
  const std::string why = refusal_of(f, "spy");
  EXPECT_NE(why.find(tampered + ": its signature does not verify against the permissions CA"), std::string::npos)
      << why;
}

TEST_F(IdentityCheck, AnExpiredCertificateIsRefused) {
  run("issue spy/expired --dir " + dir() + " --start 20200101000000Z --end 20200102000000Z");
  const std::string why = refusal_of(files_in(dir(), "spy/expired"), "spy/expired");
  EXPECT_NE(why.find("cert.pem: the certificate of spy/expired expired on Jan  2 00:00:00 2020 GMT"), std::string::npos)
      << why;
}

TEST_F(IdentityCheck, ACertificateOfAnotherCaIsRefused) {
  const std::string other = dir() + "_other";
  run("init --out " + other + " --installation prototype64-camera");
  SecurityFiles f = files_in(dir(), "controller/0");
  f.certificate = files_in(other, "controller/0").certificate;
  f.private_key = files_in(other, "controller/0").private_key;
  const std::string why = refusal_of(f, "controller/0");
  fs::remove_all(other);
  EXPECT_NE(why.find("is not accepted by the identity CA " + dir() + "/ca/identity_ca.pem"), std::string::npos) << why;
}

TEST_F(IdentityCheck, ARevokedIdentityIsRefusedAndLosesItsGrant) {
  run("issue recorder/night-shift --dir " + dir());
  EXPECT_EQ(refusal_of(files_in(dir(), "recorder/night-shift"), "recorder/night-shift"), "");
  const SecurityFiles before = files_in(dir(), "recorder/night-shift");
  run("revoke recorder/night-shift --dir " + dir());
  SecurityFiles f = files_in(dir(), "recorder/night-shift");
  f.certificate = dir() + "/revoked/recorder.night-shift/cert.pem";
  f.private_key = dir() + "/revoked/recorder.night-shift/key.pem";
  const std::string why = refusal_of(f, "recorder/night-shift");
  EXPECT_NE(why.find("is revoked (listed in " + dir() + "/identity_crl.pem)"), std::string::npos) << why;
  f.crl.clear();  // a host that was not sent the new list still finds no grant
  EXPECT_NE(refusal_of(f, "recorder/night-shift").find("grants nothing to CN=recorder/night-shift,O=MagFloor"),
            std::string::npos);
  EXPECT_EQ(before.crl, dir() + "/identity_crl.pem");
}

TEST_F(IdentityCheck, AKeyOthersCanReadIsRefused) {
  const std::string key = dir() + "/loose_key.pem";
  fs::copy_file(files_in(dir(), "sim").private_key, key);
  ::chmod(key.c_str(), 0644);
  SecurityFiles f = files_in(dir(), "sim");
  f.private_key = key;
  EXPECT_NE(refusal_of(f, "sim").find(key + ": is readable by others (mode 644)"), std::string::npos);
  f.private_key = files_in(dir(), "camera-gw").private_key;
  EXPECT_NE(refusal_of(f, "sim").find("is not the key of"), std::string::npos);
}

TEST_F(IdentityCheck, MissingFilesAreNamed) {
  SecurityFiles f = files_in(dir(), "planner/0");
  f.governance = dir() + "/nowhere.p7s";
  EXPECT_NE(refusal_of(f, "planner/0").find(dir() + "/nowhere.p7s: cannot be read (No such file or directory)"),
            std::string::npos);
  EXPECT_NE(refusal_of(files_in(dir(), "hmi/never-issued"), "hmi/never-issued").find("cert.pem: cannot be read"),
            std::string::npos);
}

}  // namespace
}  // namespace mf::security
