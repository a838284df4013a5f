// Every command the README and deploy/README.md show in their fenced blocks, run as printed (`./magfloor ...` from a
// directory of the test's own, where `./magfloor` is the project's script) against the stack `./magfloor up` starts,
// in the README's order, each checked for its exit status and a key line of its output (issue 26). A command the
// README gains without an entry below fails the test, and so does an entry the README no longer shows: the table
// and the README change together.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

struct Example {
  std::string file;
  int line = 0;
  std::string command;  // as printed, its trailing comment cut
};

// The lines of every fenced block of `path` that start a command (`./magfloor`, `docker`).
std::vector<Example> fenced_commands(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Example> out;
  std::string line;
  bool fenced = false;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind("```", 0) == 0) {
      fenced = !fenced;
      continue;
    }
    if (!fenced || !(line.rfind("./magfloor", 0) == 0 || line.rfind("docker", 0) == 0)) continue;
    // A comment starts at " #" (a '#' inside a word, as in a URL, is not one).
    const auto hash = line.find(" #");
    std::string command = line.substr(0, hash);
    command.erase(command.find_last_not_of(' ') + 1);
    out.push_back({path.filename().string(), n, command});
  }
  return out;
}

enum class RunAs {
  kOnce,       // runs to its end
  kInterrupt,  // runs until told to stop: SIGINT after a few seconds, as Ctrl-C
  kMotion,     // runs to its end, then the planner is waited for until idle
};

struct Expectation {
  RunAs run = RunAs::kOnce;
  int exit_code = 0;
  std::string key;  // a regular expression one line of its output matches
};

// Commands the test cannot run as printed, and why; everything else in the fenced blocks is run.
const std::map<std::string, std::string>& not_run() {
  static const std::map<std::string, std::string> m{
      {"./magfloor up", "the stack every other command runs against: started first, checked for its banner"},
      {"./magfloor test", "the suite this test is part of"},
      {"docker build -f docker/Dockerfile -t magfloor:latest .", "containers: issue 19 (no image is built yet)"},
      {"docker compose -f deploy/docker-compose.yml up", "containers: issue 19"},
      {"docker compose -f deploy/docker-compose.yml exec controller-0 magfloorctl status", "containers: issue 19"},
  };
  return m;
}

const std::map<std::string, Expectation>& expectations() {
  static const std::map<std::string, Expectation> m{
      {"./magfloor ctl status", {RunAs::kOnce, 0, R"(^mover 0: x .* controller active .* planner idle)"}},
      {"./magfloor ctl services", {RunAs::kOnce, 0, R"(^controller/0 +active +controller)"}},
      // A healthy start may have logged no event yet: the line that says it listens.
      {"./magfloor ctl events --follow",
       {RunAs::kInterrupt, 0, R"(^(following the events of DDS domain \d+ |\d\d:\d\d:\d\d\.\d{3} (info|warning|error) ))"}},
      {"./magfloor ctl ping", {RunAs::kOnce, 0, R"(^controller/0 +controller/0 alive)"}},
      {"./magfloor ctl goal x=10mm yaw=15deg", {RunAs::kMotion, 0, R"(^planner/0: accepted, moving)"}},
      {"./magfloor ctl shape circle r=50mm v=200mm/s loops=2", {RunAs::kMotion, 0, R"(^planner/0: accepted, running)"}},
      {"./magfloor ctl shape square side=60mm cx=0mm cy=0mm",
       {RunAs::kMotion, 0, R"(^planner/0: accepted, ramping to its start \(x -30\.0 mm, y -30\.0 mm\))"}},
      {"./magfloor ctl record circle.traj circle r=50mm v=100mm/s loops=1",
       {RunAs::kMotion, 0, R"(^planner/0: accepted, running)"}},
      {"./magfloor ctl learn circle.traj --iterations 3",
       {RunAs::kMotion, 0, R"(^learning ended: idle; run \d mean \|error\| x [0-9.]+ mm)"}},
      {"./magfloor ctl set planner.max_speed_m_per_s 0.5", {RunAs::kOnce, 0, R"(^planner/0: accepted)"}},
      {"./magfloor ctl get planner.max_speed_m_per_s",
       {RunAs::kOnce, 0, R"(^planner/0: accepted, planner.max_speed_m_per_s = 0.5 m/s \(max 5 m/s)"}},
      {"./magfloor ctl set controller.gains.kp.x 9000",
       {RunAs::kOnce, 0, R"(^controller/0: accepted, controller.gains.kp.x = 9000)"}},
      {"./magfloor ctl ki off", {RunAs::kOnce, 0, R"(^controller/0: accepted, integrators off except z)"}},
      {"./magfloor ctl ki on", {RunAs::kOnce, 0, R"(^controller/0: accepted, integrators on in every axis)"}},
      {"./magfloor ctl sim push 50mm/s 0 0", {RunAs::kOnce, 0, R"(^sim: accepted, injected: push)"}},
      {"./magfloor ctl land", {RunAs::kOnce, 0, R"(^controller/0: accepted, landed: the mover rests, 0 A)"}},
      {"./magfloor ctl selftest", {RunAs::kOnce, 0, R"(^amplifier/0: accepted, all 32 drives passed)"}},
      {"./magfloor ctl drives on", {RunAs::kOnce, 0, R"(^amplifier/0: accepted, drives enabl)"}},
      {"./magfloor ctl enable", {RunAs::kOnce, 0, R"(^controller/0: accepted, levitating)"}},
      {"./magfloor ctl drives off --land", {RunAs::kOnce, 0, R"(^amplifier/0: accepted, drives disabled)"}},
      {"./magfloor ctl reset", {RunAs::kOnce, 0, R"(^controller/0: accepted, shut-off reset)"}},
      {"./magfloor ctl recover", {RunAs::kOnce, 0, R"(^recover 4/4: levitate)"}},
      {"./magfloor spy", {RunAs::kOnce, 0, R"(^magfloor-spy: type help for the commands)"}},
      {"./magfloor spy topics verbose", {RunAs::kOnce, 0, R"(^mf/pose +mf::msg::MoverPose +1 +\d+ +\d+\.\d)"}},
      {"./magfloor spy show mf/pose --count 3", {RunAs::kOnce, 0, R"(^--- mf/pose \(mf::msg::MoverPose)"}},
      {"./magfloor spy health", {RunAs::kOnce, 0, R"(^mf/pose +\S+ +[0-9.]+ \(1000\))"}},  // the installation's rate
      {"./magfloor spy participants", {RunAs::kOnce, 0, R"(^controller/0 +[0-9a-f.]+ +eProsima Fast DDS +announced )"}},
      {"./magfloor spy mismatches", {RunAs::kOnce, 0, R"(^0 incompatible writer-reader pair\(s\))"}},
      {"./magfloor record --topics 'mf/pose,mf/controller/*' --out rec/",
       {RunAs::kInterrupt, 0, R"(^mf/pose: \d+ samples written, 0 dropped)"}},
      {"./magfloor certs init --out security",
       {RunAs::kOnce, 0, R"(^made the CAs and 12 identities for prototype64-camera in /\S+/security )"}},
      {"./magfloor certs issue spy/alice-laptop --dir security",
       {RunAs::kOnce, 0, R"(^issued spy/alice-laptop: \S+/identities/spy\.alice-laptop/cert\.pem, key )"}},
      {"./magfloor certs list --dir security", {RunAs::kOnce, 0, R"(^controller/0 +controller +notAfter=)"}},
      {"./magfloor certs revoke spy/alice-laptop --dir security",
       {RunAs::kOnce, 0, R"(^revoked spy/alice-laptop: listed in \S+/identity_crl\.pem)"}},
  };
  return m;
}

bool has_line(const std::string& output, const std::string& key) {
  return std::regex_search(output, std::regex(key, std::regex::multiline));
}

// The stack's warnings and errors (its safety events, pose gaps, deadline misses), the last `keep` of them: what a
// failure after a shut-off needs to be read, since every later command only says it was refused.
std::string warnings_and_errors(const std::string& log, size_t keep = 40) {
  std::vector<std::string> lines;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.find(" warning ") != std::string::npos || line.find(" error ") != std::string::npos) lines.push_back(line);
  std::string out;
  for (size_t i = lines.size() > keep ? lines.size() - keep : 0; i < lines.size(); ++i) out += lines[i] + "\n";
  return out.empty() ? "(none)\n" : out;
}

class ReadmeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    workdir_ = fs::temp_directory_path() / ("mf_readme_" + std::to_string(getpid()));
    fs::create_directories(workdir_);
    fs::create_symlink(fs::path(MAGFLOOR_SOURCE_ROOT) / "magfloor", workdir_ / "magfloor");
    // The tools and `up` on this test's own domain, from this build.
    setenv("MAGFLOOR_DOMAIN", std::to_string(test_domain_id()).c_str(), 1);
    setenv("MAGFLOOR_BUILD_DIR", fs::path(bin_path("x")).parent_path().parent_path().c_str(), 1);
  }
  void TearDown() override {
    clean_dds_shared_memory();
    fs::remove_all(workdir_);
  }

  std::vector<std::string> shell(const std::string& command) const {
    return {"/bin/bash", "-c", "cd '" + workdir_.string() + "' && exec " + command + " </dev/null"};
  }

  struct Outcome {
    int exit_code = -1;
    std::string output;
  };

  Outcome run(const std::string& command, RunAs how) const {
    for (int attempt = 0;; ++attempt) {
      Process p(shell(command));
      int status = -1;
      if (how == RunAs::kInterrupt) {
        std::this_thread::sleep_for(4s);
        p.signal(SIGINT);
        status = p.wait(20s);
      } else {
        status = p.wait(180s);
      }
      Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, p.output()};
      // A fresh client on a 2-core host can miss the answers while it discovers the stack (tests/support/ctl.hpp):
      // asked again, twice at most. A refusal is an answer and is not asked again.
      const bool unanswered = o.output.find("answered") != std::string::npos && o.exit_code != 0;
      if (!unanswered || attempt == 2) return o;
    }
  }

  // Until `ctl status` shows the planner idle and the controller active (a motion done).
  bool wait_idle(std::chrono::seconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      const auto s = run("./magfloor ctl status", RunAs::kOnce);
      if (has_line(s.output, R"(^mover 0: .* controller active .* planner idle)")) return true;
      std::this_thread::sleep_for(1s);
    }
    return false;
  }

  fs::path workdir_;
};

TEST_F(ReadmeTest, EveryFencedCommandRunsAsPrinted) {
  std::vector<Example> examples = fenced_commands(fs::path(MAGFLOOR_SOURCE_ROOT) / "README.md");
  const auto deploy = fenced_commands(fs::path(MAGFLOOR_SOURCE_ROOT) / "deploy/README.md");
  examples.insert(examples.end(), deploy.begin(), deploy.end());
  ASSERT_GT(examples.size(), 20u) << "the READMEs' fenced blocks were not read";

  // The table and the READMEs agree: nothing shown without a check, no check of what is not shown.
  std::set<std::string> shown;
  for (const auto& e : examples) {
    shown.insert(e.command);
    EXPECT_TRUE(expectations().count(e.command) || not_run().count(e.command))
        << e.file << ":" << e.line << ": `" << e.command << "` has no entry in tests/system/readme_test.cpp";
  }
  for (const auto& [command, _] : expectations())
    EXPECT_TRUE(shown.count(command)) << "`" << command << "` is checked but no README shows it any more";
  for (const auto& [command, why] : not_run()) {
    EXPECT_TRUE(shown.count(command)) << "`" << command << "` is listed as not run but no README shows it any more";
    std::printf("not run: %s (%s)\n", command.c_str(), why.c_str());
  }

  Process up(shell("./magfloor up"));
  ASSERT_TRUE(up.wait_for_output("MagFloor prototype64-camera up on DDS domain " + std::to_string(test_domain_id()), 120s))
      << up.output();
  ASSERT_TRUE(wait_idle(60s)) << "the stack did not levitate: " << up.output();

  bool stack_log_shown = false;
  for (const auto& e : examples) {
    const auto it = expectations().find(e.command);
    if (it == expectations().end()) continue;
    const Expectation& x = it->second;
    const Outcome o = run(e.command, x.run);
    EXPECT_EQ(o.exit_code, x.exit_code) << e.file << ":" << e.line << ": `" << e.command << "`\n" << o.output;
    EXPECT_TRUE(has_line(o.output, x.key)) << e.file << ":" << e.line << ": `" << e.command << "` printed no line like /"
                                           << x.key << "/:\n" << o.output;
    if (x.run == RunAs::kMotion) {
      EXPECT_TRUE(wait_idle(60s)) << e.file << ":" << e.line << ": `" << e.command << "` left the mover moving or down";
    }
    if (HasFailure() && !stack_log_shown) {
      stack_log_shown = true;
      std::printf("the stack's warnings and errors up to %s:%d:\n%s", e.file.c_str(), e.line,
                  warnings_and_errors(up.output()).c_str());
    }
  }
  // The files the examples write landed where the operator stood.
  EXPECT_TRUE(fs::exists(workdir_ / "circle.traj"));
  EXPECT_TRUE(fs::exists(workdir_ / "rec" / "mf_pose.csv"));
  up.signal(SIGINT);
  EXPECT_NE(up.wait(60s), -1) << "./magfloor up did not stop on Ctrl-C";
}

}  // namespace
}  // namespace mf::testing
