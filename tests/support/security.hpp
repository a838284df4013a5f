#pragma once
// DDS Security for multi-process tests and benchmarks (issue 20): a security directory made as an operator makes one
// (tools/security/magfloor-certs, Debian's openssl), and command lines that run with one of its identities.
#include <string>
#include <vector>

namespace mf::testing {

// `./magfloor certs init --out dir --installation ... --streams ...`; throws std::runtime_error with its output if
// it fails.
void make_security_dir(const std::string& dir, const std::string& installation = "prototype64-camera",
                       const std::string& streams = "encrypt");

// `argv` run by env(1) with MAGFLOOR_SECURITY_DIR=dir and MAGFLOOR_IDENTITY=identity (what the tools and the test
// peers read); an empty identity runs it with neither, as a participant without any identity.
std::vector<std::string> with_identity(const std::string& dir, const std::string& identity,
                                       const std::vector<std::string>& argv);

}  // namespace mf::testing
