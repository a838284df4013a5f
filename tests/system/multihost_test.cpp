// The closed loop across hosts (issue 10): prototype64-racks, its two sections' amplifiers each on a rack PC of its
// own, the plant simulator on another, the controller, fusion, gateways and planner on a third: network
// namespaces on one bridge (tests/support/testbed.hpp), DDS over UDP between them (profile magfloor_lan, no
// shared memory), with simple multicast discovery and with a Fast DDS discovery server. The Vicon datagrams cross
// the bridge too (plant -> control host). Observed with magfloorctl on the control host.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/config/loader.hpp"
#include "common/dds/clock.hpp"
#include "common/launch/launch_plan.hpp"
#include "tests/support/ctl.hpp"
#include "tests/support/process.hpp"
#include "tests/support/testbed.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

enum class Discovery { kMulticast, kServer };

std::string host_of(const std::string& instance, const config::Installation& inst) {
  if (instance == "sim") return "plant";
  if (instance.rfind("amplifier/", 0) == 0) {
    const int id = std::stoi(instance.substr(10));
    for (const auto& s : inst.stator().sections())
      if (static_cast<int>(s.id()) == id) return s.host();
  }
  return "control";
}

class MultiHost : public ::testing::Test {
 protected:
  void start(Discovery discovery) {
    clean_dds_shared_memory();
    const auto source = std::filesystem::path(MAGFLOOR_SOURCE_ROOT) / "deploy/config/prototype64-racks.textproto";
    installation_ = config::load_installation_file(source);
    std::vector<std::string> hosts{"plant", "control"};
    for (const auto& s : installation_.stator().sections()) hosts.push_back(s.host());
    bed_ = std::make_unique<TestBed>(hosts);
    const std::string control = bed_->address("control");

    // The installation as shipped, but on the test bed's network: DDS over UDP, the Vicon stream to the control
    // host's address.
    std::ifstream in(source);
    std::stringstream text;
    text << in.rdbuf();
    std::string cfg = std::regex_replace(text.str(), std::regex(R"(participant_profile: "magfloor_localhost")"),
                                         R"(participant_profile: "magfloor_lan")");
    cfg = std::regex_replace(cfg, std::regex(R"(listen_address: "127.0.0.1")"),
                             "listen_address: \"" + control + "\" send_to: \"" + control + "\"");
    config_ = "/tmp/mf_multihost_" + std::to_string(test_domain_id()) + ".textproto";
    std::ofstream(config_) << cfg;

    env_ = {"MAGFLOOR_DDS_PROFILE=magfloor_lan"};
    std::vector<std::string> extra;
    if (discovery == Discovery::kServer) {
      const std::string server = control + ":11811";
      processes_.push_back(std::make_unique<Process>(
          bed_->on("control", {"/usr/bin/fast-discovery-server", "-i", "0", "-l", control, "-p", "11811"})));
      env_.push_back("MAGFLOOR_DISCOVERY_SERVER=" + server);
      extra = {"--discovery-server", server};
    }
    launch::LaunchOptions o;
    o.config_file = config_;
    o.domain_id = test_domain_id();
    for (const auto& spec : launch::launch_plan(installation_, o)) {
      std::vector<std::string> argv{bin_path(spec.executable)};
      argv.insert(argv.end(), spec.args.begin(), spec.args.end());
      argv.insert(argv.end(), extra.begin(), extra.end());
      processes_.push_back(std::make_unique<Process>(bed_->on(host_of(spec.instance, installation_), argv, env_)));
      instances_.push_back(spec.instance);
    }
  }

  void TearDown() override {
    while (!processes_.empty()) processes_.pop_back();  // reverse order: controllers before amplifiers
    bed_.reset();
  }

  Process& process(const std::string& instance) {
    const auto it = std::find(instances_.begin(), instances_.end(), instance);
    const size_t offset = processes_.size() - instances_.size();  // the discovery server comes first
    return *processes_.at(offset + static_cast<size_t>(it - instances_.begin()));
  }

  CtlResult ctl(const std::vector<std::string>& args) {
    return run_ctl_idempotent(args, 4, 30s, bed_->on("control", {}, env_));
  }

  json status() {
    const auto r = ctl({"status", "--json"});
    // The JSON object is the line that starts with '{' (Fast DDS may have logged before it).
    std::istringstream in(r.output);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] == '{') return json::parse(line, nullptr, false);
    return json();
  }

  // Waits until the controller is active with the measured pose within tol of (x, y, 6 mm).
  bool wait_levitating(double x_mm, double y_mm, double tol_mm, std::chrono::seconds timeout, json* last = nullptr) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      const json s = status();
      if (last) *last = s;
      const json movers = s.is_object() ? s.value("movers", json::array()) : json::array();
      if (!movers.empty() && movers[0].contains("pose") && movers[0].contains("controller")) {
        const json& m = movers[0];
        const json& p = m["pose"];
        if (m["controller"].value("state", "") == "active" && std::abs(p["z_mm"].get<double>() - 6.0) < tol_mm &&
            std::abs(p["x_mm"].get<double>() - x_mm) < tol_mm && std::abs(p["y_mm"].get<double>() - y_mm) < tol_mm)
          return true;
      }
      std::this_thread::sleep_for(500ms);
    }
    return false;
  }

  std::string logs() {
    std::string out;
    for (size_t i = 0; i < instances_.size(); ++i) out += "---- " + instances_[i] + "\n" + process(instances_[i]).output();
    return out;
  }

  void expect_each_section_on_its_own_host() {
    for (const auto& s : installation_.stator().sections()) {
      const auto pids = bed_->pids(s.host());
      const int amplifier = process("amplifier/" + std::to_string(s.id())).pid();
      EXPECT_NE(std::find(pids.begin(), pids.end(), amplifier), pids.end()) << "amplifier/" << s.id();
      EXPECT_EQ(pids.size(), 1u) << s.host() << " runs only its amplifier";
    }
  }

  void lifts_holds_and_tracks() {
    json last;
    ASSERT_TRUE(wait_levitating(0, 0, 0.2, 60s, &last)) << last.dump() << "\n" << logs();
    // Holding: the measured pose stays put over a few seconds.
    for (int i = 0; i < 4; ++i) {
      std::this_thread::sleep_for(700ms);
      ASSERT_TRUE(wait_levitating(0, 0, 0.1, 5s, &last)) << last.dump();
    }
    const auto goal = ctl({"goal", "x=10mm"});
    ASSERT_EQ(goal.exit_code, 0) << goal.output;
    ASSERT_TRUE(wait_levitating(10, 0, 0.3, 20s, &last)) << last.dump() << "\n" << logs();
  }

  config::Installation installation_;
  std::unique_ptr<TestBed> bed_;
  std::string config_;
  std::vector<std::string> env_;
  std::vector<std::unique_ptr<Process>> processes_;
  std::vector<std::string> instances_;
};

TEST_F(MultiHost, LiftsHoldsAndTracksWithMulticastDiscovery) {
  start(Discovery::kMulticast);
  expect_each_section_on_its_own_host();
  lifts_holds_and_tracks();
}

TEST_F(MultiHost, LiftsHoldsAndTracksWithADiscoveryServer) {
  start(Discovery::kServer);
  expect_each_section_on_its_own_host();
  lifts_holds_and_tracks();
}

TEST_F(MultiHost, ACutSectionLinkFailsItSafeAndShutsTheMoverOffNamingIt) {
  start(Discovery::kMulticast);
  json last;
  ASSERT_TRUE(wait_levitating(0, 0, 0.2, 60s, &last)) << last.dump() << "\n" << logs();
  bed_->cut("rack1");
  // The section's amplifier, alone on its host, misses its targets and goes to 0 A by itself.
  EXPECT_TRUE(process("amplifier/1").wait_for_output("section 1 fail-safe", 5s)) << process("amplifier/1").output();
  // The controller, which no longer hears from section 1, shuts the mover off and says which section.
  const auto until = std::chrono::steady_clock::now() + 10s;
  bool shut_off = false;
  while (!shut_off && std::chrono::steady_clock::now() < until) {
    last = status();
    const json movers = last.is_object() ? last.value("movers", json::array()) : json::array();
    shut_off = !movers.empty() && movers[0].contains("controller") && movers[0]["controller"].value("shutoff_section", -1) == 1;
  }
  ASSERT_TRUE(shut_off) << last.dump() << "\n" << process("controller/0").output();
  EXPECT_NE(last["movers"][0]["controller"]["state"], "active");
  EXPECT_EQ(last["movers"][0]["controller"]["max_abs_current_a"], 0.0) << last.dump();

  // Plugged back in and reset, it levitates again.
  bed_->restore("rack1");
  std::this_thread::sleep_for(3s);  // the amplifier's targets and the controller's reports flow again
  const auto reset = ctl({"reset"});
  ASSERT_EQ(reset.exit_code, 0) << reset.output;
  const auto enable = ctl({"enable"});
  ASSERT_EQ(enable.exit_code, 0) << enable.output;
  ASSERT_TRUE(wait_levitating(0, 0, 0.2, 60s, &last)) << last.dump() << "\n" << logs();
}

TEST_F(MultiHost, KillingTheControllerLeavesEverySectionAtZeroAmps) {
  start(Discovery::kMulticast);
  json last;
  ASSERT_TRUE(wait_levitating(0, 0, 0.2, 60s, &last)) << last.dump() << "\n" << logs();
  process("controller/0").signal(SIGKILL);
  for (const auto& s : installation_.stator().sections()) {
    const std::string id = std::to_string(s.id());
    EXPECT_TRUE(process("amplifier/" + id).wait_for_output("section " + id + " fail-safe", 5s))
        << process("amplifier/" + id).output();
  }
  // What the sections report: every one fail-safe at 0 A.
  const auto until = std::chrono::steady_clock::now() + 10s;
  bool all_zero = false;
  while (!all_zero && std::chrono::steady_clock::now() < until) {
    last = status();
    all_zero = last.is_object() && last["sections"].size() == static_cast<size_t>(installation_.stator().sections_size());
    for (const auto& sec : last.value("sections", json::array()))
      all_zero = all_zero && sec["state"] == "failsafe" && sec["max_abs_current_a"].get<double>() < 0.02;
  }
  EXPECT_TRUE(all_zero) << last.dump();
}

}  // namespace
}  // namespace mf::testing
