// Another vendor's DDS joins the levitating floor (issue 25): Debian's Cyclone DDS 0.10, its types built from the
// project's IDL by its own idlc (cyclone_probe.c), against `magfloor-launch` with the magfloor_interop profile
// (TypeInformation left out of discovery, deploy/qos/magfloor_qos.xml). Cyclone discovers every topic the floor's
// own spy does, with the same type names; reads the pose at its rate with values that decode; gets the
// controller's reply to a command; its writer with a QoS the amplifier's reader does not accept is reported by the
// spy and never matched; and its leaving costs each service one log line.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

// Cyclone on loopback only, as the floor's localhost profiles (a test's traffic stays on this machine), with a
// 2 s lease so that its leaving is seen soon.
constexpr const char* kCycloneConfig =
    "<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"lo\" multicast=\"true\"/></Interfaces>"
    "<AllowMulticast>true</AllowMulticast></General><Discovery><LeaseDuration>2 s</LeaseDuration></Discovery>"
    "</Domain></CycloneDDS>";

// The services of prototype64-camera, as they name themselves in the stack's log.
const std::vector<std::string> kServices{"supervisor", "sim", "amplifier/0", "camera-gw", "pose-fusion",
                                         "controller/0", "planner/0"};

struct ProbeRun {
  int status = -1;
  std::string output;
};

std::string domain() { return std::to_string(test_domain_id()); }

ProbeRun probe(const std::vector<std::string>& args, std::chrono::seconds wait) {
  std::vector<std::string> argv{test_bin_path("mf-cyclone-probe"), domain()};
  argv.insert(argv.end(), args.begin(), args.end());
  Process p(argv);
  ProbeRun run;
  run.status = p.wait(wait);
  run.output = p.output();
  return run;
}

// The probe's lines that start with `key`, the key left out.
std::vector<std::string> lines_of(const std::string& output, const std::string& key) {
  std::vector<std::string> out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + " ", 0) == 0) out.push_back(line.substr(key.size() + 1));
  return out;
}

class Interop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("CYCLONEDDS_URI", kCycloneConfig, 1);
    // The installation as shipped, on the interop profile and a camera port of the test's own.
    std::ifstream in(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/prototype64-camera.textproto");
    std::stringstream text;
    text << in.rdbuf();
    std::string config = std::regex_replace(text.str(), std::regex("port: 51001"),
                                            "port: " + std::to_string(52000 + test_domain_id()));
    config = std::regex_replace(config, std::regex("participant_profile: \"magfloor_localhost\""),
                                "participant_profile: \"magfloor_interop\"");
    config_ = "/tmp/mf_interop_" + domain() + ".textproto";
    std::ofstream(config_) << config;
    up_ = new Process({bin_path("magfloor-launch"), "--config", config_, "--domain", domain()});
    levitating_ = up_->wait_for_output("start-up: levitating", 120s);
  }
  static void TearDownTestSuite() {
    up_->signal(SIGTERM);
    up_->wait(20s);
    delete up_;
    up_ = nullptr;
    clean_dds_shared_memory();
    std::remove(config_.c_str());
  }
  void SetUp() override {
    ASSERT_TRUE(levitating_) << "the stack did not levitate:\n" << up_->notable_output();
    ASSERT_TRUE(up_->running()) << up_->notable_output();
  }
  void TearDown() override {
    if (HasFailure()) std::cout << "the stack's notable lines:\n" << up_->notable_output() << std::flush;
  }
  // The floor's own spy, once.
  static std::string spy(const std::vector<std::string>& args) {
    std::vector<std::string> argv{bin_path("magfloor-spy"), "--domain", domain()};
    argv.insert(argv.end(), args.begin(), args.end());
    Process p(argv);
    p.wait(30s);
    return p.output();
  }

  static inline Process* up_ = nullptr;
  static inline std::string config_;
  static inline bool levitating_ = false;
};

TEST_F(Interop, CycloneDiscoversEveryTopicTheSpyDoesWithItsTypeName) {
  // What the floor's own spy sees: every topic with a writer or reader, and its type.
  std::set<std::string> ours;
  const std::string spied = spy({"--json", "--wait", "4", "topics"});
  const auto topics = nlohmann::json::parse(spied.substr(spied.find('[')));
  for (const auto& t : topics) ours.insert(t["name"].get<std::string>() + " " + t["type"].get<std::string>());
  ASSERT_GE(ours.size(), 10u) << spied;
  ASSERT_TRUE(ours.count("mf/pose mf::msg::MoverPose")) << spied;

  const ProbeRun run = probe({"topics", "5"}, 30s);
  ASSERT_EQ(run.status, 0) << run.output;
  std::set<std::string> theirs;
  for (const auto& line : lines_of(run.output, "endpoint")) {
    const std::string topic_and_type = line.substr(2);  // "W " or "R "
    if (topic_and_type.rfind("DCPS", 0) != 0) theirs.insert(topic_and_type);  // not Cyclone's own builtin readers
  }
  EXPECT_EQ(theirs, ours) << "Cyclone's discovery:\n" << run.output << "\nthe spy's:\n" << spied;
}

TEST_F(Interop, CycloneReadsThePoseAtItsRateWithValuesThatDecode) {
  const ProbeRun run = probe({"pose", "3"}, 30s);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto stats = lines_of(run.output, "pose");
  ASSERT_EQ(stats.size(), 1u) << run.output;
  long samples = 0, valid = 0;
  double rate_hz = 0, z_min_mm = 0, z_max_mm = 0, z_mean_mm = 0;
  ASSERT_EQ(std::sscanf(stats[0].c_str(), "samples %ld rate_hz %lf valid %ld z_min_mm %lf z_max_mm %lf z_mean_mm %lf",
                        &samples, &rate_hz, &valid, &z_min_mm, &z_max_mm, &z_mean_mm), 6)
      << stats[0];
  // 1 kHz from fusion, best effort to a normal-priority reader on a 2-core host: most of it, not all of it.
  EXPECT_GT(rate_hz, 800) << stats[0];
  EXPECT_GE(valid, samples * 99 / 100) << stats[0];
  // Levitating at 6.0 mm: every decoded pose within 0.1 mm of it.
  EXPECT_NEAR(z_mean_mm, 6.0, 0.1) << stats[0];
  EXPECT_GT(z_min_mm, 5.9) << stats[0];
  EXPECT_LT(z_max_mm, 6.1) << stats[0];
}

TEST_F(Interop, ACycloneCommandGetsTheControllersReply) {
  const ProbeRun run = probe({"ping", "controller", "8"}, 30s);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto replies = lines_of(run.output, "reply");
  ASSERT_EQ(replies.size(), 1u) << run.output;
  EXPECT_EQ(replies[0].rfind("controller/0 accepted", 0), 0u) << run.output;
}

TEST_F(Interop, TheSpyReportsACycloneWriterWhoseQosTheAmplifierRefuses) {
  Process writer({test_bin_path("mf-cyclone-probe"), domain(), "coil-targets-exclusive", "10"});
  ASSERT_TRUE(writer.wait_for_output("participant ", 10s)) << writer.output();
  std::string mismatches, participants;
  for (int attempt = 0; attempt < 3; ++attempt) {
    mismatches = spy({"--wait", "3", "mismatches"});
    if (mismatches.find("mf/coil_targets: writer") != std::string::npos) break;
  }
  EXPECT_NE(mismatches.find("(Eclipse Cyclone DDS) does not match reader amplifier/0 (eProsima Fast DDS)"),
            std::string::npos) << mismatches;
  EXPECT_NE(mismatches.find("incompatible QoS, ownership: the reader's is shared, the writer's exclusive"),
            std::string::npos) << mismatches;
  participants = spy({"--wait", "3", "participants"});
  EXPECT_NE(participants.find("Eclipse Cyclone DDS"), std::string::npos) << participants;
  EXPECT_EQ(writer.wait(20s), 0) << writer.output();
  // Never matched: not one target from it could reach a coil.
  EXPECT_NE(writer.output().find("coil-targets matched 0"), std::string::npos) << writer.output();
  EXPECT_TRUE(up_->running()) << up_->notable_output();
}

TEST_F(Interop, EveryReaderOfTheFloorAsksForWhatTheQosTableSays) {
  Process table_run({bin_path("magfloor-qos-table"), "--json"});
  ASSERT_EQ(table_run.wait(20s), 0) << table_run.output();
  std::map<std::string, nlohmann::json> requested;  // by topic: what docs/interop/QOS.md says its readers ask for
  for (const auto& row : nlohmann::json::parse(table_run.output())) requested[row["topic"]] = row["reader"];
  const std::string spied = spy({"--json", "--wait", "4", "readers"});
  const auto readers = nlohmann::json::parse(spied.substr(spied.find('[')));
  const std::set<std::string> services(kServices.begin(), kServices.end());
  std::set<std::string> seen;
  int compared = 0;
  for (const auto& r : readers) {
    if (!services.count(r["participant"].get<std::string>())) continue;
    seen.insert(r["participant"].get<std::string>());
    const std::string topic = r["topic"];
    ASSERT_TRUE(requested.count(topic)) << topic << " is read by " << r["participant"] << " but not in the table";
    for (const auto& [policy, value] : requested[topic].items())
      EXPECT_EQ(r[policy], value) << r["participant"] << "'s reader of " << topic << ": " << policy;
    ++compared;
  }
  // Every service reads its commands; the controller the pose, the amplifier its targets, ... (18 readers in all).
  EXPECT_EQ(seen, services) << spied;
  EXPECT_GE(compared, 15) << spied;
}

TEST_F(Interop, ACycloneParticipantLeavingCostsEachServiceOneLogLine) {
  const size_t before = up_->output().size();
  const ProbeRun run = probe({"topics", "1"}, 30s);
  ASSERT_EQ(run.status, 0) << run.output;
  const auto guid = lines_of(run.output, "participant");
  ASSERT_EQ(guid.size(), 1u) << run.output;
  // Its lease (2 s) and the services' next check of it.
  ASSERT_TRUE(up_->wait_for_output("lost participant (unnamed) (" + guid[0], 15s)) << up_->output().substr(before);
  std::this_thread::sleep_for(3s);
  const std::string after = up_->output().substr(before);
  std::map<std::string, int> lines, lost;
  std::istringstream in(after);
  for (std::string line; std::getline(in, line);) {
    for (const auto& service : kServices) {
      if (line.find("[" + service + "]") == std::string::npos) continue;
      if (line.find("fastdds") != std::string::npos || line.find(guid[0]) != std::string::npos) ++lines[service];
      if (line.find("lost participant (unnamed) (" + guid[0] + ", Eclipse Cyclone DDS)") != std::string::npos)
        ++lost[service];
    }
  }
  for (const auto& service : kServices) {
    EXPECT_EQ(lost[service], 1) << service << " did not say it lost the Cyclone participant:\n" << after;
    EXPECT_LE(lines[service], 1) << service << " logged more than the one line:\n" << after;
  }
}

}  // namespace
}  // namespace mf::testing
