// Issue 10's multi-host tests. The closed loop across hosts: prototype64-racks, its two sections' amplifiers each on a rack PC of its
// own, the plant simulator on another, the controller, fusion, gateways and planner on a third: network
// namespaces on one bridge (tests/support/testbed.hpp), DDS over UDP between them (profile magfloor_lan, no
// shared memory), with simple multicast discovery and with a Fast DDS discovery server. The Vicon datagrams cross
// the bridge too (plant -> control host). Observed with magfloorctl on the control host.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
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
#include "tests/support/failsafe_margin.hpp"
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

// Seconds since local midnight of the first log line containing `text` ("15:19:50.227 error [...] ..."), or -1.
double logged_at(const std::string& log, const std::string& text) {
  const auto at = log.find(text);
  if (at == std::string::npos) return -1;
  const auto line = log.rfind('\n', at);
  const std::string stamp = log.substr(line == std::string::npos ? 0 : line + 1, 12);
  int h = 0, m = 0;
  double sec = 0;
  if (std::sscanf(stamp.c_str(), "%d:%d:%lf", &h, &m, &sec) != 3) return -1;
  return h * 3600.0 + m * 60.0 + sec;
}

// Now, on the same clock as the services' log lines.
double now_of_day() {
  const int64_t ns = dds::wall_ns();
  const time_t t = static_cast<time_t>(ns / 1'000'000'000);
  tm local{};
  localtime_r(&t, &local);
  return local.tm_hour * 3600.0 + local.tm_min * 60.0 + local.tm_sec + static_cast<double>(ns % 1'000'000'000) * 1e-9;
}

// After the targets' source was killed at `killed` (now_of_day), the amplifier logs its section's fail-safe within
// the installation's deadline, with the log's 1 ms resolution and the machine's stalls on top (failsafe_margin.hpp);
// how long after, in `after_s_out`.
void expect_failsafe_within_deadline(Process& amplifier, int section, double killed, double deadline_s,
                                     const char* cause, double* after_s_out = nullptr) {
  const std::string text = "section " + std::to_string(section) + " fail-safe";
  ASSERT_TRUE(amplifier.wait_for_output(text, 5s)) << amplifier.output();
  const double after_s = logged_at(amplifier.output(), text) - killed;
  ::testing::Test::RecordProperty("section" + std::to_string(section) + "_failsafe_after_ms", std::to_string(after_s * 1e3));
  std::printf("section %d: fail-safe %.0f ms after %s (deadline %.0f ms)\n", section, after_s * 1e3, cause,
              deadline_s * 1e3);
  EXPECT_LT(after_s, deadline_s + kFailsafeStallMarginS) << "section " << section;
  if (after_s_out) *after_s_out = after_s;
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
      Process& amplifier = process("amplifier/" + std::to_string(s.id()));
      // If it is not there, whether it still runs and what it said (seen once: rack0 empty just after start).
      EXPECT_NE(std::find(pids.begin(), pids.end(), amplifier.pid()), pids.end())
          << "amplifier/" << s.id() << " (pid " << amplifier.pid() << (amplifier.running() ? ", running" : ", exited")
          << ") is not in " << s.host() << "'s namespace; its output:\n" << amplifier.output();
      EXPECT_EQ(pids.size(), 1u) << s.host() << " runs only its amplifier";
    }
  }

  void lifts_holds_and_tracks() {
    json last;
    ASSERT_TRUE(wait_levitating(0, 0, 0.2, 60s, &last)) << last.dump() << "\n" << logs();
    // Holding: the measured pose stays put over a few seconds.
    for (int i = 0; i < 4; ++i) {
      std::this_thread::sleep_for(700ms);
      ASSERT_TRUE(wait_levitating(0, 0, 0.1, 5s, &last)) << last.dump() << "\n" << logs();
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
  // Cut off for longer than a participant's lease (4 s), each side lets the other go on time: sending to peers
  // that no longer answer ARP never blocks a thread (the UDP transport's non-blocking send). A blocking send had
  // the section's feedback thread and its event thread wait in sendto, the socket full of datagrams queued for
  // ARP; its lease timers came late, it kept peers that had let it go, and after the cable came back those never
  // matched its endpoints again: every enable was refused, "1 of 2 amplifiers answered".
  ASSERT_TRUE(process("amplifier/1").wait_for_output("lost participant controller/0", 8s))
      << process("amplifier/1").output();
  ASSERT_TRUE(process("controller/0").wait_for_output("lost participant amplifier/1", 8s))
      << process("controller/0").output();
  // Each lets the other go at the lease's end after the last datagram across, the same moment (6 ms apart
  // measured; 2.1 s with the blocking send).
  const double let_go_apart_s = logged_at(process("amplifier/1").output(), "lost participant controller/0") -
                                logged_at(process("controller/0").output(), "lost participant amplifier/1");
  std::printf("the two sides let each other go %.0f ms apart\n", let_go_apart_s * 1e3);
  EXPECT_LT(std::abs(let_go_apart_s), 1.0);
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
  // The hosts find each other again at the next discovery announcement, a second on. Until then the controller's
  // enable is refused ("1 of 2 amplifiers answered"), and the operator tries again.
  const auto give_up = std::chrono::steady_clock::now() + 30s;
  CtlResult enable{-1, ""};
  do {
    std::this_thread::sleep_for(1s);
    const auto reset = ctl({"reset"});
    ASSERT_EQ(reset.exit_code, 0) << reset.output;
    last = status();  // where the mover came to rest, just before it lifts
    enable = ctl({"enable"});
  } while (enable.exit_code != 0 && std::chrono::steady_clock::now() < give_up);
  ASSERT_EQ(enable.exit_code, 0) << enable.output << "\n" << logs();
  // It lifts where it came to rest (the planner's reference follows a mover that does not levitate): no jump.
  double rest_x_mm = 0, rest_y_mm = 0;
  if (const json movers = last.is_object() ? last.value("movers", json::array()) : json::array();
      !movers.empty() && movers[0].contains("pose")) {
    rest_x_mm = movers[0]["pose"]["x_mm"].get<double>();
    rest_y_mm = movers[0]["pose"]["y_mm"].get<double>();
  }
  // Lifted with the integrators of all axes but z off (§3.2), as the operator's enable does; then ki on.
  ASSERT_TRUE(wait_levitating(rest_x_mm, rest_y_mm, 1.0, 60s, &last)) << last.dump() << "\n" << logs();
  const auto ki = ctl({"ki", "on"});
  ASSERT_EQ(ki.exit_code, 0) << ki.output;
  EXPECT_TRUE(wait_levitating(rest_x_mm, rest_y_mm, 0.2, 30s, &last))
      << "rest (" << rest_x_mm << ", " << rest_y_mm << ") mm\n" << last.dump() << "\n" << logs();
}

TEST_F(MultiHost, KillingTheControllerLeavesEverySectionAtZeroAmps) {
  start(Discovery::kMulticast);
  json last;
  ASSERT_TRUE(wait_levitating(0, 0, 0.2, 60s, &last)) << last.dump() << "\n" << logs();
  const double killed = now_of_day();
  process("controller/0").signal(SIGKILL);
  const double deadline_s = installation_.amplifier().target_deadline_s();
  for (const auto& s : installation_.stator().sections()) {
    const int id = static_cast<int>(s.id());
    ASSERT_NO_FATAL_FAILURE(expect_failsafe_within_deadline(process("amplifier/" + std::to_string(id)), id, killed,
                                                            deadline_s, "the controller was killed"));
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

// The MagFloor's eight sections, each amplifier on a rack PC of its own, fed by one target writer on the control
// host (the full 16-process MagFloor loop needs more than this machine's two cores in real time; its safety, the
// part each rack PC owns, runs here): every section follows, a cut link fails that section safe alone, and a dead
// writer fails every section safe within the installation's deadline.
class MagFloorRacks : public ::testing::Test {
 protected:
  void SetUp() override {
    clean_dds_shared_memory();
    installation_ = config::load_installation_file(std::filesystem::path(MAGFLOOR_SOURCE_ROOT) /
                                                   "deploy/config/magfloor-camera.textproto");
    std::vector<std::string> hosts{"control"};
    for (const auto& sec : installation_.stator().sections()) hosts.push_back(sec.host());
    bed_ = std::make_unique<TestBed>(hosts);
    // Fair scheduling for the eight amplifiers on two cores, as in amplifier_system_test.
    const std::vector<std::string> lan{"MAGFLOOR_DDS_PROFILE=magfloor_lan", "MAGFLOOR_TEST_DDS_PROFILE=magfloor_lan"};
    env_ = lan;
    env_.push_back("MAGFLOOR_REALTIME=off");
    for (const auto& sec : installation_.stator().sections()) {
      const std::string id = std::to_string(sec.id());
      amplifiers_.push_back(std::make_unique<Process>(bed_->on(
          sec.host(), {bin_path("magfloor-amplifier"), "--installation", "magfloor-camera", "--section", id, "--instance",
                       "amplifier/" + id, "--domain", domain(), "--dds-profile", "magfloor_lan"},
          env_)));
    }
    const auto on = run_ctl_idempotent({"--installation", "magfloor-camera", "drives", "on"}, 10, 60s,
                                       bed_->on("control", {}, env_));
    ASSERT_EQ(on.exit_code, 0) << on.output;
    // The writer stands in for the controller, and is scheduled as one: its loop real-time, so that a normal
    // process beside the suite (a busy loop, a build) cannot hold it for the deadline before it is killed (seen:
    // two sections failed safe 17 and 22 ms after the kill, their last targets 8 and 3 ms before it).
    writer_ = std::make_unique<Process>(
        bed_->on("control", {test_bin_path("mf-dds-peer"), "publish-targets", domain(), "8"}, lan));
    for (int s = 0; s < 8; ++s)
      ASSERT_TRUE(amplifiers_[s]->wait_for_output("section " + std::to_string(s) + ": idle -> active", 30s))
          << amplifiers_[s]->output();
  }
  void TearDown() override {
    writer_.reset();
    amplifiers_.clear();
    bed_.reset();
  }
  static std::string domain() { return std::to_string(test_domain_id()); }

  config::Installation installation_;
  std::unique_ptr<TestBed> bed_;
  std::vector<std::string> env_;
  std::vector<std::unique_ptr<Process>> amplifiers_;
  std::unique_ptr<Process> writer_;
};

TEST_F(MagFloorRacks, ACutLinkFailsOnlyThatSectionSafe) {
  bed_->cut("rack5");
  ASSERT_TRUE(amplifiers_[5]->wait_for_output("section 5 fail-safe", 5s)) << amplifiers_[5]->output();
  std::this_thread::sleep_for(1s);
  for (int s = 0; s < 8; ++s)
    if (s != 5) {
      EXPECT_EQ(amplifiers_[s]->output().find("fail-safe"), std::string::npos) << amplifiers_[s]->output();
    }
  // Plugged back in, the section follows its targets again (the writer re-enables every 0.5 s).
  bed_->restore("rack5");
  EXPECT_TRUE(amplifiers_[5]->wait_for_output("section 5: failsafe -> active", 10s)) << amplifiers_[5]->output();
}

TEST_F(MagFloorRacks, ADeadWriterFailsEverySectionSafeWithinTheDeadline) {
  std::this_thread::sleep_for(1s);
  const double killed = now_of_day();
  writer_->signal(SIGKILL);
  const double deadline_s = installation_.amplifier().target_deadline_s();
  for (int s = 0; s < 8; ++s) {
    double after_s = 0;
    ASSERT_NO_FATAL_FAILURE(expect_failsafe_within_deadline(*amplifiers_[s], s, killed, deadline_s, "the writer died", &after_s));
    EXPECT_GT(after_s, deadline_s - 0.002) << "section " << s << ": not before the deadline, the writer wrote until killed";
  }
}

}  // namespace
}  // namespace mf::testing
