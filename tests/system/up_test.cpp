// ./magfloor up and magfloorctl as a user meets them: real processes, real DDS.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/ctl.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

std::string domain() { return std::to_string(test_domain_id()); }

Finished run(std::vector<std::string> argv, std::chrono::milliseconds timeout = 20s) {
  auto r = run_to_exit(std::move(argv), timeout);
  EXPECT_FALSE(r.timed_out) << "did not finish: " << r.output;
  return r;
}

CtlResult ctl(std::vector<std::string> args) {
  auto r = run_ctl(std::move(args), 0, 20s);
  EXPECT_NE(r.exit_code, -1) << "did not finish: " << r.output;
  return r;
}

class UpTest : public ::testing::Test {
 protected:
  void TearDown() override { clean_dds_shared_memory(); }
};

TEST_F(UpTest, StatusWithoutASystemSaysSoAndFails) {
  const auto r = ctl({"status", "--timeout", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no MagFloor system answered on DDS domain " + domain() + " within 1.0 s"), std::string::npos)
      << r.output;
}

TEST_F(UpTest, UpAnswersStatusAndPingThenStopsCleanly) {
  Process up({bin_path("magfloor-launch"), "--installation", "prototype64-camera", "--domain", domain()});
  ASSERT_TRUE(up.wait_for_output("MagFloor prototype64-camera up on DDS domain " + domain(), 10s)) << up.output();
  std::smatch m;
  const std::string banner = up.output();
  ASSERT_TRUE(std::regex_search(banner, m, std::regex(R"(supervisor\s+pid (\d+))"))) << banner;
  const pid_t supervisor = std::stoi(m[1].str());

  // The services announce themselves as they come up (the plant loads its tables first): ask until all are there.
  const std::vector<std::string> instances{"sim", "amplifier/0", "camera-gw", "pose-fusion", "controller/0", "planner/0"};
  auto text = ctl({"status"});
  for (int attempt = 0; attempt < 10; ++attempt) {
    bool all = text.output.find("mover 0: x") != std::string::npos;
    for (const auto& i : instances) all = all && text.output.find(i) != std::string::npos;
    if (all) break;
    std::this_thread::sleep_for(1s);
    text = ctl({"status"});
  }
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("installation prototype64-camera: 1 section, 64 coils"), std::string::npos) << text.output;
  // The whole stack: plant, amplifier, camera gateway, fusion, controller and planner, each a process.
  for (const auto& instance : instances)
    EXPECT_NE(text.output.find(instance), std::string::npos) << instance << " missing: " << text.output;
  EXPECT_NE(text.output.find("mover 0: x"), std::string::npos) << text.output;

  const auto json = ctl({"status", "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto line = json.output.substr(json.output.find('{'));
  const auto j = nlohmann::json::parse(line.substr(0, line.find('\n')));
  EXPECT_EQ(j["installation"]["name"], "prototype64-camera");
  EXPECT_EQ(j["installation"]["coils"], 64);
  nlohmann::json sup;
  for (const auto& s : j["services"])
    if (s["instance"] == "supervisor") sup = s;
  ASSERT_FALSE(sup.is_null()) << j.dump();
  EXPECT_EQ(sup["state"], "active");
  EXPECT_EQ(sup["pid"], supervisor);
  // Who the launch plan has that said nothing: nobody here.
  ASSERT_TRUE(j.contains("missing")) << j.dump();
  EXPECT_TRUE(j["missing"].is_array() && j["missing"].empty()) << j["missing"].dump();

  const auto ping = ctl({"ping", "--timeout", "5"});
  EXPECT_EQ(ping.exit_code, 0) << ping.output;
  EXPECT_NE(ping.output.find("supervisor alive"), std::string::npos) << ping.output;

  up.signal(SIGTERM);
  const int status = up.wait(15s);
  ASSERT_NE(status, -1) << up.output();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << up.output();
  EXPECT_NE(up.output().find("all stopped"), std::string::npos);
  EXPECT_NE(::kill(supervisor, 0), 0) << "the supervisor outlived the launcher";

  const auto after = ctl({"status", "--timeout", "1"});
  EXPECT_EQ(after.exit_code, 1) << after.output;
}

TEST_F(UpTest, ADeadServiceStopsTheRestAndFails) {
  Process up({bin_path("magfloor-launch"), "--domain", domain()});
  ASSERT_TRUE(up.wait_for_output("look:", 10s)) << up.output();
  std::smatch m;
  const std::string banner = up.output();
  ASSERT_TRUE(std::regex_search(banner, m, std::regex(R"(supervisor\s+pid (\d+))")));
  ::kill(std::stoi(m[1].str()), SIGKILL);
  const int status = up.wait(15s);
  ASSERT_NE(status, -1);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << up.output();
  EXPECT_NE(up.output().find("supervisor (pid " + m[1].str() + ") killed by signal 9"), std::string::npos) << up.output();
}

// The first run as a new user meets it (issue 17): `./magfloor up` with an empty magnetics cache builds (nothing to
// do by now), generates the ground-truth table showing its progress and the time left, and then levitates.
TEST_F(UpTest, TheFirstUpMakesTheTableShowingItsProgressAndThenLevitates) {
  const auto cache = std::filesystem::temp_directory_path() / ("mf_up_cache_" + domain());
  std::filesystem::remove_all(cache);
  Process up({"/usr/bin/env", "MAGFLOOR_CACHE_DIR=" + cache.string(), std::string(MAGFLOOR_SOURCE_ROOT) + "/magfloor",
              "up", "--domain", domain()});
  EXPECT_TRUE(up.wait_for_output("magfloor: building", 60s)) << up.output();
  ASSERT_TRUE(up.wait_for_output("generating the ground-truth wrench table", 300s)) << up.output();
  EXPECT_TRUE(up.wait_for_output("s left", 120s)) << up.output();
  ASSERT_TRUE(up.wait_for_output("table written in", 600s)) << up.output();
  EXPECT_TRUE(std::filesystem::exists(cache) && !std::filesystem::is_empty(cache));
  ASSERT_TRUE(up.wait_for_output("start-up: levitating", 120s)) << up.output();
  up.signal(SIGINT);
  const int status = up.wait(30s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << up.output();
  std::filesystem::remove_all(cache);
}

// The shared-memory files a process has mapped (/proc/<pid>/maps): Fast DDS's ports and segments live in /dev/shm.
std::vector<std::string> shared_memory_maps(pid_t pid) {
  std::vector<std::string> found;
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find("/dev/shm/") != std::string::npos) found.push_back(line);
  return found;
}

// Issue 26: a client killed with SIGKILL must not deafen the next, nor disturb the stack. 20 times in a row a
// `ctl events --follow` joins and is killed; every `ctl status` after it answers, and no service has had to make
// one of its shared-memory ports anew: a tool shares no memory with the services (ParticipantOptions::tool), so
// its death leaves no port's mutex held (before, 1 run in 6 had a status hear nothing for 3 s after such a kill).
TEST_F(UpTest, TwentyKilledClientsInARowNeverDeafenTheNext) {
  Process up({bin_path("magfloor-launch"), "--installation", "prototype64-camera", "--domain", domain()});
  ASSERT_TRUE(up.wait_for_output("look:", 10s)) << up.output();
  auto first = ctl({"status"});
  for (int attempt = 0; attempt < 10 && first.exit_code != 0; ++attempt) first = ctl({"status"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const size_t kills_from = up.output().size();
  for (int i = 0; i < 20; ++i) {
    const size_t log_from = up.output().size();
    Process follow({bin_path("magfloorctl"), "--domain", domain(), "events", "--follow"});
    std::this_thread::sleep_for(800ms);  // joined and matched: it has sent to the services, they to it
    follow.signal(SIGKILL);
    follow.wait(5s);
    const auto status = ctl({"status", "--timeout", "3"});
    // The stack's log since this client joined tells a deaf client from a disturbed stack.
    const std::string log = up.output().substr(log_from);
    ASSERT_EQ(status.exit_code, 0) << "after kill " << i + 1 << ": " << status.output << "\nthe stack:\n" << log;
    ASSERT_NE(status.output.find("services (7)"), std::string::npos)
        << "after kill " << i + 1 << ": " << status.output << "\nthe stack:\n" << log;
  }
  EXPECT_EQ(up.output().find("RTPS_TRANSPORT_SHM", kills_from), std::string::npos)
      << "a service's shared-memory port was disturbed:\n" << up.output().substr(kills_from);
  up.signal(SIGINT);
  const int status = up.wait(30s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << up.output();
}

// Ctrl-C on a following client ends it cleanly (it leaves the domain); while it ran it had mapped no shared memory.
TEST_F(UpTest, CtrlCOnEventsFollowEndsItCleanlyAndItMapsNoSharedMemory) {
  Process follow({bin_path("magfloorctl"), "--domain", domain(), "events", "--follow"});
  std::this_thread::sleep_for(1500ms);
  ASSERT_TRUE(std::filesystem::exists("/proc/" + std::to_string(follow.pid()) + "/maps")) << follow.output();
  const auto maps = shared_memory_maps(follow.pid());
  EXPECT_TRUE(maps.empty()) << "the client mapped " << maps.size() << " shared-memory file(s), the first: "
                            << (maps.empty() ? "" : maps.front());
  follow.signal(SIGINT);
  const int status = follow.wait(10s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << follow.output();
}

TEST_F(UpTest, ABrokenConfigStartsNothing) {
  const std::string file = "/tmp/mf_up_test_broken_" + domain() + ".textproto";
  std::ofstream(file) << "name: \"broken\"\nstator { sections { id: 0 rows: 0 cols: 8 } }\n";
  const auto r = run({bin_path("magfloor-launch"), "--config", file, "--domain", domain()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("configuration refused, nothing started: " + file + ":2:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stator.sections[0].rows"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("pid"), std::string::npos) << "something was started: " << r.output;
  std::remove(file.c_str());
}

TEST_F(UpTest, ServiceRefusesABadConfigAndABadLogLevel) {
  const auto bad_config = run({bin_path("magfloor-supervisor"), "--installation", "no-such-floor"});
  EXPECT_EQ(bad_config.exit_code, 2);
  EXPECT_NE(bad_config.output.find("no-such-floor: no such installation"), std::string::npos) << bad_config.output;
  const auto bad_level = run({bin_path("magfloor-supervisor"), "--log-level", "loud"});
  EXPECT_EQ(bad_level.exit_code, 2);
  EXPECT_NE(bad_level.output.find("--log-level 'loud'"), std::string::npos) << bad_level.output;
}

}  // namespace
}  // namespace mf::testing
