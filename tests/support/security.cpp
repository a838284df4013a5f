#include "tests/support/security.hpp"

#include <sys/wait.h>

#include <chrono>
#include <stdexcept>

#include "tests/support/process.hpp"

namespace mf::testing {

std::vector<std::string> with_identity(const std::string& dir, const std::string& identity,
                                       const std::vector<std::string>& argv) {
  std::vector<std::string> full{"/usr/bin/env", "-u", "MAGFLOOR_SECURITY_DIR", "-u", "MAGFLOOR_IDENTITY",
                                std::string("MAGFLOOR_BIN_DIR=") + MAGFLOOR_BIN_DIR};
  if (!identity.empty()) {
    full.push_back("MAGFLOOR_SECURITY_DIR=" + dir);
    full.push_back("MAGFLOOR_IDENTITY=" + identity);
  }
  full.insert(full.end(), argv.begin(), argv.end());
  return full;
}

void make_security_dir(const std::string& dir, const std::string& installation, const std::string& streams) {
  Process certs(with_identity(dir, "", {std::string(MAGFLOOR_SOURCE_ROOT) + "/tools/security/magfloor-certs", "init",
                                        "--out", dir, "--installation", installation, "--streams", streams}));
  const int status = certs.wait(std::chrono::seconds(60));
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("magfloor-certs init --out " + dir + " failed: " + certs.output());
}

}  // namespace mf::testing
