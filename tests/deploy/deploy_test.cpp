// The deployment files: deploy/docker-compose.yml is accepted by Debian's docker-compose and runs exactly the
// installation's processes (one amplifier per section); the systemd units pass systemd-analyze verify.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/config/loader.hpp"
#include "common/launch/launch_plan.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;
const std::filesystem::path kRoot = MAGFLOOR_SOURCE_ROOT;

struct RunResult {
  int status;
  std::string output;
};

RunResult run(std::vector<std::string> argv) {
  Process p(std::move(argv));
  const int status = p.wait(60s);
  return {status, p.output()};
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(DockerCompose, ConfigAcceptsTheFile) {
  const RunResult r = run({"/usr/bin/docker-compose", "-f", (kRoot / "deploy/docker-compose.yml").string(), "config", "-q"});
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST(DockerCompose, RunsExactlyTheInstallationsProcesses) {
  const RunResult r = run({"/usr/bin/docker-compose", "-f", (kRoot / "deploy/docker-compose.yml").string(), "config", "--services"});
  ASSERT_EQ(r.status, 0) << r.output;
  std::set<std::string> services;
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) services.insert(line);
  const auto installation = config::load_installation_file(kRoot / "deploy/config/magfloor-camera.textproto");
  std::set<std::string> expected;
  for (const auto& p : launch::launch_plan(installation, {}))
    expected.insert(std::regex_replace(p.instance, std::regex("/"), "-"));
  EXPECT_EQ(services, expected);
  EXPECT_EQ(installation.stator().sections_size(), 8);
}

TEST(DockerCompose, EachAmplifierDrivesTheSectionItIsNamedFor) {
  const std::string text = read(kRoot / "deploy/docker-compose.yml");
  const std::regex amplifier(R"re(  amplifier-(\d+):\n(?:    .*\n)*?    command: \[[^\]]*"--section", "(\d+)")re");
  int found = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), amplifier); it != std::sregex_iterator(); ++it, ++found)
    EXPECT_EQ((*it)[1], (*it)[2]) << "amplifier-" << (*it)[1] << " runs section " << (*it)[2];
  EXPECT_EQ(found, 8);
}

TEST(SystemdUnits, VerifyAcceptsThem) {
  // The units name /usr/local/bin; here the binaries are in the build tree, so a copy points there.
  const auto dir = std::filesystem::temp_directory_path() / ("mf_units_" + std::to_string(test_domain_id()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<std::string> argv{"/usr/bin/systemd-analyze", "verify", "--man=no"};
  for (const auto& e : std::filesystem::directory_iterator(kRoot / "deploy/systemd")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".service" && e.path().extension() != ".target") continue;
    const std::string text = std::regex_replace(read(e.path()), std::regex("/usr/local/bin/"), std::string(MAGFLOOR_BIN_DIR) + "/");
    // A template is verified as an instance of itself: section 3, mover 0.
    const std::string file = name.find("@.") == std::string::npos
                                 ? name
                                 : std::regex_replace(name, std::regex("@\\."), name.find("amplifier") != std::string::npos ? "@3." : "@0.");
    std::ofstream(dir / file) << text;
    argv.push_back((dir / file).string());
  }
  ASSERT_GE(argv.size(), 3u + 10u);
  const RunResult r = run(argv);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("magfloor"), std::string::npos) << r.output;  // no complaint about any unit
}

}  // namespace
}  // namespace mf::testing
