// The MagFloor's eight amplifier processes, one per section, over real DDS: each takes only its own section's
// targets, and when the target writer dies every section ramps to 0 A and says so on mf/events.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cmath>
#include <thread>

#include "coilsPubSubTypes.h"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "systemPubSubTypes.h"
#include "common/config/loader.hpp"
#include "tests/support/failsafe_margin.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

// Eight amplifiers, the writer and this observer on two cores: with real-time threads in the services the
// observer and the writer (ordinary processes) would be the ones starved. Fair scheduling for all here; the
// levitation test runs the real-time configuration.
const bool kFairScheduling = [] { return ::setenv("MAGFLOOR_REALTIME", "off", 1) == 0; }();

double deadline_ms() {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  return inst.amplifier().target_deadline_s() * 1e3;
}

using namespace std::chrono_literals;

constexpr int kSections = 8;

int ctl(std::vector<std::string> args) {
  std::vector<std::string> argv{bin_path("magfloorctl"), "--installation", "magfloor-camera"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--domain", std::to_string(test_domain_id()), "--timeout", "10"});
  setenv("MAGFLOOR_DDS_PROFILE", "magfloor_localhost_udp", 1);
  Process p(argv);
  const int status = p.wait(30s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << p.output();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// UDP on loopback, no shared memory: the writer is SIGKILLed, and a shared-memory port it leaves locked stalls
// other writers into it for about a second (Fast DDS's zombie-port recovery), which would measure DDS, not us.
constexpr const char* kProfile = "magfloor_localhost_udp";

TEST(Amplifiers, EightSectionsEachFollowTheirOwnTargetsAndFailSafeWhenTheWriterDies) {
  setenv("MAGFLOOR_TEST_DDS_PROFILE", kProfile, 1);  // for the target writer (mf-dds-peer)
  const std::string domain = std::to_string(test_domain_id());
  std::vector<std::unique_ptr<Process>> amps;
  for (int s = 0; s < kSections; ++s)
    amps.push_back(std::make_unique<Process>(std::vector<std::string>{
        bin_path("magfloor-amplifier"), "--installation", "magfloor-camera", "--section", std::to_string(s), "--instance",
        "amplifier/" + std::to_string(s), "--domain", domain, "--log-level", "warn", "--dds-profile", kProfile}));
  mf::dds::ParticipantOptions o;
  o.domain_id = test_domain_id();
  o.name = "test/amplifiers";
  o.profile = kProfile;
  mf::dds::Participant participant(o);
  mf::dds::Reader<mf::msg::CoilFeedbackPubSubType> feedback(participant, mf::dds::kCoilFeedbackTopic, nullptr, nullptr,
                                                            [](auto& q) { q.history().depth = 64; });
  mf::dds::Reader<mf::msg::EventPubSubType> events(participant, mf::dds::kEventsTopic);

  ASSERT_EQ(ctl({"drives", "on"}), 0);
  Process writer({test_bin_path("mf-dds-peer"), "publish-targets", domain, std::to_string(kSections)});

  // Each section settles on its own pattern: proof it got its own targets and no other section's.
  std::array<bool, kSections> following{};
  std::array<int, kSections> last_state{};
  const auto until = std::chrono::steady_clock::now() + 20s;
  mf::msg::CoilFeedback fb;
  while (std::chrono::steady_clock::now() < until &&
         !std::all_of(following.begin(), following.end(), [](bool b) { return b; })) {
    feedback.wait_for_data(20ms);
    while (feedback.take(fb)) {
      const int s = fb.section_id();
      ASSERT_LT(s, kSections);
      bool match = fb.state() == mf::msg::SECTION_ACTIVE;
      for (int i = 0; i < fb.coil_count() && match; ++i)
        match = std::abs(fb.measured_current_a()[i] - (0.1 * (s + 1) + 0.001 * i)) < 0.03;
      following[s] = following[s] || match;
      last_state[s] = fb.state();
    }
  }
  for (int s = 0; s < kSections; ++s)
    ASSERT_TRUE(following[s]) << "section " << s << " never followed its targets (state " << last_state[s] << ")\n"
                              << amps[s]->output();
  // Kill the writer at a moment when every section is active (a stall of this shared machine can have put one
  // in fail-safe; the writer re-enables it within 0.5 s).
  std::array<int, kSections> latest{};
  const auto settle = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < settle) {
    feedback.wait_for_data(5ms);
    while (feedback.take(fb)) latest[fb.section_id()] = fb.state();
    if (std::all_of(latest.begin(), latest.end(), [](int s) { return s == mf::msg::SECTION_ACTIVE; })) break;
  }
  ASSERT_TRUE(std::all_of(latest.begin(), latest.end(), [](int s) { return s == mf::msg::SECTION_ACTIVE; }));
  mf::msg::Event e;
  while (events.take(e)) {
  }

  const int64_t killed_ns = mf::dds::wall_ns();
  writer.signal(SIGKILL);
  std::array<int64_t, kSections> zero_ns{}, failsafe_ns{};
  std::array<bool, kSections> event{};
  const auto end = std::chrono::steady_clock::now() + 5s;
  auto done = [&] {
    for (int s = 0; s < kSections; ++s)
      if (!zero_ns[s] || !event[s]) return false;
    return true;
  };
  while (std::chrono::steady_clock::now() < end && !done()) {
    feedback.wait_for_data(5ms);
    while (feedback.take(fb)) {
      const int s = fb.section_id();
      if (fb.state() == mf::msg::SECTION_FAILSAFE && !failsafe_ns[s]) failsafe_ns[s] = fb.stamp().measured_ns();
      bool all_zero = failsafe_ns[s] != 0;
      for (int i = 0; i < fb.coil_count() && all_zero; ++i) all_zero = std::abs(fb.measured_current_a()[i]) < 0.02;
      if (all_zero && !zero_ns[s]) zero_ns[s] = fb.stamp().measured_ns();
    }
    while (events.take(e))
      if (e.kind() == mf::msg::EVENT_FAILSAFE && e.section_id() >= 0 && e.section_id() < kSections) event[e.section_id()] = true;
  }
  for (int s = 0; s < kSections; ++s) {
    ASSERT_NE(failsafe_ns[s], 0) << "section " << s << " never went fail-safe";
    ASSERT_NE(zero_ns[s], 0) << "section " << s << " never reached 0 A";
    EXPECT_TRUE(event[s]) << "section " << s << " published no event";
    const double to_failsafe_ms = static_cast<double>(failsafe_ns[s] - killed_ns) / 1e6;
    const double ramp_ms = static_cast<double>(zero_ns[s] - failsafe_ns[s]) / 1e6;
    RecordProperty("section" + std::to_string(s) + "_failsafe_ms_ramp_ms",
                   std::to_string(to_failsafe_ms) + " " + std::to_string(ramp_ms));
    // The installation's deadline, then 0 A within 2 ms (the ramp itself is held to 2 ms exactly in the section
    // controller's unit test). Measured here through the feedback (1 ms apart, 1.5 ms of bus delay) of eight
    // processes sharing two cores with this test: generous margins (failsafe_margin.hpp), the figures are recorded.
    EXPECT_LT(to_failsafe_ms, deadline_ms() + kFailsafeStallMarginS * 1e3) << "section " << s;
    EXPECT_LE(ramp_ms, 2.0 + 1.5 + 15.0) << "section " << s;
  }
  for (auto& a : amps) a->signal(SIGTERM);
  for (auto& a : amps) {
    const int status = a->wait(10s);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << a->output();
  }
  clean_dds_shared_memory();
}

}  // namespace
}  // namespace mf::testing
