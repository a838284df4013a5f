// The floor with DDS Security on (issue 20), as an operator runs it: identities made by ./magfloor certs (Debian's
// openssl), the prototype started with --security-dir, and every kind of participant the plant network could hold
// tried against it: the floor's own tools, a stranger with no identity, an identity without the grant, and services
// given broken files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/support/ctl.hpp"
#include "tests/support/process.hpp"
#include "tests/support/security.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr uint64_t kIntruderCycle = 1'000'000'000'000;  // mf-dds-peer intrude-targets numbers its targets from here

std::string domain() { return std::to_string(test_domain_id()); }

Finished run(std::vector<std::string> argv, std::chrono::milliseconds timeout = 60s) {
  auto r = run_to_exit(std::move(argv), timeout);
  EXPECT_FALSE(r.timed_out) << "did not finish: " << r.output;
  return r;
}

std::string certs() { return std::string(MAGFLOOR_SOURCE_ROOT) + "/tools/security/magfloor-certs"; }

std::vector<std::string> as(const std::string& dir, const std::string& identity, std::vector<std::string> argv) {
  return with_identity(dir, identity, argv);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The count of feedback samples in which the amplifier reports applying an intruder's targets, and of all read.
std::pair<int, int> intruder_cycles_applied(const std::string& dir) {
  // A spy's discovery takes the handshakes too: it waits up to 10 s for the topic.
  const auto feedback = run(as(dir, "spy", {bin_path("magfloor-spy"), "--domain", domain(), "--wait", "10", "--json",
                                            "--count", "400", "show", "mf/coil_feedback"}));
  int samples = 0, intruder = 0;
  const std::regex applied(R"re("applied_target_cycle"\s*:\s*(\d+))re");
  for (auto it = std::sregex_iterator(feedback.output.begin(), feedback.output.end(), applied);
       it != std::sregex_iterator(); ++it) {
    ++samples;
    if (std::stoull((*it)[1].str()) >= kIntruderCycle) ++intruder;
  }
  return {intruder, samples};
}

// Permissions for `identity` from the topic table `table_file`, signed (S/MIME) with the permissions CA of `ca_dir`
// into `dir`/permissions.p7s, as magfloor-certs would sign them there.
void sign_permissions(const std::string& table_file, const std::string& identity, const std::string& ca_dir,
                      const std::string& dir) {
  const auto written = run({bin_path("magfloor-security"), "--topics", table_file, "permissions", "--not-after",
                            "2036-01-01T00:00:00", "--out", dir + "/permissions.xml", identity});
  ASSERT_EQ(written.exit_code, 0) << written.output;
  for (const char* doc : {"permissions", "governance"}) {
    const auto signed_doc = run({"/usr/bin/openssl", "smime", "-sign", "-text", "-in", dir + "/" + doc + ".xml",
                                 "-out", dir + "/" + doc + ".p7s", "-signer", ca_dir + "/ca/permissions_ca.pem",
                                 "-inkey", ca_dir + "/ca/permissions_ca.key"});
    ASSERT_EQ(signed_doc.exit_code, 0) << signed_doc.output;
  }
}

// The prototype's amplifier started with the security directory `dir`, to its exit.
Finished start_amplifier(const std::string& dir) {
  return run({bin_path("magfloor-amplifier"), "--installation", "prototype64-camera", "--domain", domain(),
              "--instance", "amplifier/0", "--section", "0", "--security-dir", dir},
             30s);
}

class SecureFloor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string((fs::temp_directory_path() / ("mf_secure_floor_" + std::to_string(getpid()))).string());
    make_security_dir(*dir_);
    up_ = new Process({bin_path("magfloor-launch"), "--installation", "prototype64-camera", "--domain", domain(),
                       "--security-dir", *dir_});
    levitating_ = up_->wait_for_output("start-up: levitating", 120s);
  }
  static void TearDownTestSuite() {
    delete up_;
    clean_dds_shared_memory();
    fs::remove_all(*dir_);
    delete dir_;
  }
  void SetUp() override { ASSERT_TRUE(levitating_) << up_->notable_output(); }

  static const std::string& dir() { return *dir_; }
  // A copy of the security directory to break one file of.
  static std::string copy_of_dir(const std::string& name) {
    const std::string copy = *dir_ + "_" + name;
    fs::remove_all(copy);
    fs::copy(*dir_, copy, fs::copy_options::recursive);
    return copy;
  }
  static CtlResult ctl(const std::string& identity, std::vector<std::string> args, int timeout_s = 3) {
    return run_ctl(std::move(args), timeout_s, 30s, with_identity(dir(), identity, {}));
  }

  static inline std::string* dir_ = nullptr;
  static inline Process* up_ = nullptr;
  static inline bool levitating_ = false;
};

TEST_F(SecureFloor, LiftsHoldsAndTracksAGoal) {
  auto status = ctl("magfloorctl", {"status"});
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("mover 0: x"), std::string::npos) << status.output;
  const auto goal = run_ctl_idempotent({"goal", "x=10mm"}, 3, 30s, with_identity(dir(), "magfloorctl", {}));
  ASSERT_EQ(goal.exit_code, 0) << goal.output;
  std::smatch m;
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::this_thread::sleep_for(500ms);
    status = ctl("magfloorctl", {"status", "--json"});
    if (std::regex_search(status.output, m, std::regex(R"re("x_mm"\s*:\s*([-0-9.e]+))re")) &&
        std::abs(std::stod(m[1].str()) - 10.0) < 0.5)
      break;
  }
  ASSERT_TRUE(std::regex_search(status.output, m, std::regex(R"re("x_mm"\s*:\s*([-0-9.e]+))re"))) << status.output;
  EXPECT_NEAR(std::stod(m[1].str()), 10.0, 0.5) << status.output;
  EXPECT_TRUE(up_->running());
}

TEST_F(SecureFloor, AStrangerDiscoversNothingAndDrivesNoCoil) {
  // No identity: the spy finds no MagFloor endpoint, magfloorctl no service.
  const auto topics = run(as(dir(), "", {bin_path("magfloor-spy"), "--domain", domain(), "--wait", "3", "topics"}));
  EXPECT_EQ(topics.output.find("mf/"), std::string::npos) << topics.output;
  const auto status = ctl("", {"status"}, 2);
  EXPECT_EQ(status.exit_code, 1) << status.output;
  EXPECT_NE(status.output.find("no MagFloor system answered"), std::string::npos) << status.output;

  // Its coil targets at 1 kHz for 3 s: the amplifier applies none of them. It reports the cycle of the targets in
  // effect in every feedback sample; read by the floor's own spy.
  Process intruder(as(dir(), "", {test_bin_path("mf-dds-peer"), "intrude-targets", domain(), "1"}));
  ASSERT_TRUE(intruder.wait_for_output("publishing", 10s)) << intruder.output();
  std::this_thread::sleep_for(1s);
  const auto [intruder_cycles, samples] = intruder_cycles_applied(dir());
  EXPECT_GE(samples, 100);
  EXPECT_EQ(intruder_cycles, 0);
  EXPECT_TRUE(intruder.running()) << intruder.output();  // it kept writing all along
  EXPECT_TRUE(up_->running());
}

TEST_F(SecureFloor, AnIdentityWithoutTheGrantCannotWriteCoilTargetsOrCommands) {
  // The recorder's identity is valid, and its grant reads only.
  const auto targets = run(as(dir(), "recorder", {test_bin_path("mf-dds-peer"), "intrude-targets", domain(), "1"}), 30s);
  EXPECT_EQ(targets.exit_code, 1) << targets.output;
  EXPECT_NE(targets.output.find("could not create a writer on mf/coil_targets: " + dir() +
                                "/permissions.p7s does not let recorder publish mf/coil_targets"),
            std::string::npos)
      << targets.output;
  // The spy's: it reads, it does not command.
  const auto command = ctl("spy", {"enable"});
  EXPECT_NE(command.exit_code, 0) << command.output;
  EXPECT_NE(command.output.find("does not let spy publish mf/command"), std::string::npos) << command.output;
}

// The recorder's real identity, with permissions its holder signed with a CA of its own, granting it the coil
// targets: its own participant accepts them, the floor's amplifier does not, and says so on mf/events.
TEST_F(SecureFloor, AValidIdentityWithForgedPermissionsIsRefusedAndNamed) {
  const std::string forged = copy_of_dir("forged");
  const std::string rogue = dir() + "_rogue";
  fs::remove_all(rogue);
  make_security_dir(rogue);
  std::string table = read_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/topics.textproto");
  const auto at = table.find("writers: \"controller\"", table.find("name: \"mf/coil_targets\""));
  ASSERT_NE(at, std::string::npos);
  table.insert(at, "writers: \"recorder\"\n  ");
  std::ofstream(forged + "/forged_topics.textproto") << table;
  sign_permissions(forged + "/forged_topics.textproto", "recorder", rogue, forged);
  fs::copy_file(rogue + "/ca/permissions_ca.pem", forged + "/ca/permissions_ca.pem",
                fs::copy_options::overwrite_existing);

  Process intruder(as(forged, "recorder", {test_bin_path("mf-dds-peer"), "intrude-targets", domain(), "1"}));
  ASSERT_TRUE(intruder.wait_for_output("publishing as participant ", 20s)) << intruder.output();
  std::smatch m;
  const std::string said = intruder.output();
  ASSERT_TRUE(std::regex_search(said, m, std::regex(R"(publishing as participant (\S+))"))) << said;
  const std::string intruder_guid = m[1].str();
  std::this_thread::sleep_for(2s);
  const auto [applied, samples] = intruder_cycles_applied(dir());
  EXPECT_GE(samples, 100);
  EXPECT_EQ(applied, 0);
  EXPECT_TRUE(intruder.running()) << intruder.output();

  CtlResult events{};
  for (int attempt = 0; attempt < 10; ++attempt) {
    events = ctl("magfloorctl", {"events"});
    if (events.output.find(intruder_guid) != std::string::npos) break;
    std::this_thread::sleep_for(1s);
  }
  std::string named;
  std::istringstream lines(events.output);
  for (std::string line; std::getline(lines, line);)
    if (line.find(intruder_guid) != std::string::npos && line.find("amplifier/0") != std::string::npos) named = line;
  EXPECT_NE(named.find("DDS Security"), std::string::npos) << "no event of amplifier/0 names " << intruder_guid << ":\n"
                                                           << events.output;
  fs::remove_all(forged);
  fs::remove_all(rogue);
}

// What goes over the wire: the services send the spy its 1 kHz poses by UDP on loopback (a tool has no shared memory),
// captured there with tcpdump while the spy prints them. Every pose carries its measurement time, an exact 64-bit
// integer: in plaintext each would be in the capture as its 8 little-endian bytes (without security, the spy's poses
// come so). Encrypted, none is. The participants' own announcements stay readable (DDS Security 1.1 leaves them so,
// and the handshake carries each one's signed permissions document in the clear): the capture holds their names, so
// it did see the traffic.
TEST_F(SecureFloor, ACaptureOfThePoseStreamShowsNoPlaintextPose) {
  const std::string pcap = dir() + "_capture.pcap";
  Process tcpdump({"/usr/bin/tcpdump", "-i", "lo", "-U", "-w", pcap, "udp"});
  ASSERT_TRUE(tcpdump.wait_for_output("listening on lo", 10s)) << tcpdump.output();
  const auto poses = run(as(dir(), "spy", {bin_path("magfloor-spy"), "--domain", domain(), "--wait", "10", "--json",
                                           "--count", "300", "show", "mf/pose"}));
  std::this_thread::sleep_for(500ms);
  tcpdump.signal(SIGINT);
  ASSERT_NE(tcpdump.wait(10s), -1);
  const std::string bytes = read_file(pcap);
  fs::remove(pcap);
  std::vector<int64_t> stamps;
  const std::regex measured(R"re("measured_ns"\s*:\s*(\d+))re");
  for (auto it = std::sregex_iterator(poses.output.begin(), poses.output.end(), measured);
       it != std::sregex_iterator(); ++it)
    stamps.push_back(std::stoll((*it)[1].str()));
  ASSERT_GE(stamps.size(), 100u) << poses.output.substr(0, 2000);
  int in_plaintext = 0;
  for (const int64_t stamp : stamps) {
    char little_endian[8];
    for (int i = 0; i < 8; ++i) little_endian[i] = static_cast<char>((static_cast<uint64_t>(stamp) >> (8 * i)) & 0xff);
    if (bytes.find(std::string(little_endian, 8)) != std::string::npos) ++in_plaintext;
  }
  EXPECT_EQ(in_plaintext, 0) << "of " << stamps.size() << " poses the spy printed";
  EXPECT_GT(bytes.size(), 100'000u);
  EXPECT_NE(bytes.find("controller/0"), std::string::npos);
}

TEST_F(SecureFloor, TheSpyWithItsReadOnlyIdentitySeesEveryTopic) {
  const auto topics = run(as(dir(), "spy", {bin_path("magfloor-spy"), "--domain", domain(), "--wait", "4",
                                            "topics", "verbose"}));
  EXPECT_EQ(topics.exit_code, 0) << topics.output;
  for (const char* topic : {"mf/pose", "mf/coil_targets", "mf/coil_feedback", "mf/controller/status",
                            "mf/controller/state", "mf/reference", "mf/service/state", "mf/events"})
    EXPECT_NE(topics.output.find(topic), std::string::npos) << topic << " missing:\n" << topics.output;
}

TEST_F(SecureFloor, AServiceWithATamperedPermissionsFileRefusesToStart) {
  const std::string copy = copy_of_dir("tampered");
  std::string text = read_file(copy + "/permissions.p7s");
  const auto at = text.find("<subscribe>");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "<publish>  ");
  std::ofstream(copy + "/permissions.p7s") << text;
  const auto started = start_amplifier(copy);
  fs::remove_all(copy);
  EXPECT_EQ(started.exit_code, 1) << started.output;
  EXPECT_NE(started.output.find("identity amplifier/0 refused: " + copy +
                                "/permissions.p7s: its signature does not verify against the permissions CA"),
            std::string::npos)
      << started.output;
}

// Permissions signed by the floor's own CA, from a table that forgot one of the amplifier's topics.
TEST_F(SecureFloor, AServiceMissingAPermissionItMustHaveRefusesToStart) {
  const std::string copy = copy_of_dir("narrow");
  std::string table = read_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/topics.textproto");
  const auto topic = table.find("name: \"mf/coil_feedback\"");
  const auto writer = table.find("  writers: \"amplifier\"\n", topic);
  ASSERT_NE(writer, std::string::npos);
  table.erase(writer, std::string("  writers: \"amplifier\"\n").size());
  std::ofstream(copy + "/narrow_topics.textproto") << table;
  sign_permissions(copy + "/narrow_topics.textproto", "amplifier/0", copy, copy);
  const auto started = start_amplifier(copy);
  fs::remove_all(copy);
  EXPECT_NE(started.exit_code, 0) << started.output;
  EXPECT_NE(started.output.find("could not create a writer on mf/coil_feedback: " + copy +
                                "/permissions.p7s does not let amplifier/0 publish mf/coil_feedback"),
            std::string::npos)
      << started.output;
}

TEST_F(SecureFloor, AServiceWithAnExpiredCertificateRefusesToStart) {
  const std::string copy = copy_of_dir("expired");
  const auto issued = run(as(copy, "", {certs(), "issue", "planner/0", "--dir", copy, "--start", "20250101000000Z",
                                        "--end", "20250601000000Z"}));
  ASSERT_EQ(issued.exit_code, 0) << issued.output;
  const auto started = run({bin_path("magfloor-planner"), "--installation", "prototype64-camera", "--domain",
                            domain(), "--instance", "planner/0", "--security-dir", copy}, 30s);
  fs::remove_all(copy);
  EXPECT_EQ(started.exit_code, 1) << started.output;
  EXPECT_NE(started.output.find("the certificate of planner/0 expired on Jun  1 00:00:00 2025 GMT"), std::string::npos)
      << started.output;
}

}  // namespace
}  // namespace mf::testing
