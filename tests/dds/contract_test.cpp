// The DDS contract between real processes: every topic type crosses a process boundary intact, the section
// filter delivers only the section asked for, and a dead writer is seen as a deadline miss and an mf/events record.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "common/config/stator_limits.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/samples.hpp"
#include "common/launch/spawn.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

mf::dds::ParticipantOptions options(const std::string& name) {
  mf::dds::ParticipantOptions o;
  o.domain_id = test_domain_id();
  o.name = name;
  return o;
}

class ContractTest : public ::testing::Test {
 protected:
  void TearDown() override { clean_dds_shared_memory(); }
};

TEST_F(ContractTest, EveryTopicTypeRoundTripsBetweenProcesses) {
  Process peer({test_bin_path("mf-dds-peer"), "echo", std::to_string(test_domain_id())});
  ASSERT_TRUE(peer.wait_for_output("echo ready", 10s)) << peer.output();
  mf::dds::Participant participant(options("test/echo"));
  int checked = 0;
  for_each_topic([&]<class PubSubT>(const mf::dds::TopicSpec& spec) {
    using Data = typename PubSubT::type;
    std::string echo_name;
    mf::dds::Writer<PubSubT> writer(participant, spec);
    mf::dds::Reader<PubSubT> reader(participant, echo_of(spec, echo_name));
    ASSERT_TRUE(writer.wait_for_readers(1, 5s)) << spec.name;
    Data sent;
    fill(sent, 42);
    Data received;
    bool got = false;
    // Best-effort topics may drop a sample before the peer's echo writer has matched us: send until one returns.
    for (int attempt = 0; attempt < 100 && !got; ++attempt) {
      writer.write(sent);
      if (reader.wait_for_data(50ms)) got = reader.take(received);
    }
    ASSERT_TRUE(got) << spec.name << " never came back";
    EXPECT_TRUE(received == sent) << spec.name << " changed on its way through another process";
    ++checked;
  });
  EXPECT_EQ(checked, static_cast<int>(mf::dds::kAllTopics.size()));
}

TEST_F(ContractTest, SectionFilterDeliversOnlyThatSection) {
  Process publisher({test_bin_path("mf-dds-peer"), "publish-targets", std::to_string(test_domain_id()), "8"});
  ASSERT_TRUE(publisher.wait_for_output("publishing", 10s));
  mf::dds::Participant participant(options("test/filter"));
  const auto filter = mf::dds::section_filter(mf::dds::kCoilTargetsTopic, 3);
  mf::dds::Reader<mf::msg::CoilTargetsPubSubType> reader(participant, mf::dds::kCoilTargetsTopic, nullptr, &filter);
  int received = 0;
  int other = 0;
  mf::msg::CoilTargets first;
  for (int i = 0; i < 200 && !reader.take(first); ++i) reader.wait_for_data(50ms);  // matched and flowing
  ASSERT_EQ(first.section_id(), 3);
  const auto until = std::chrono::steady_clock::now() + 1000ms;  // 1000 samples of section 3 are written
  while (std::chrono::steady_clock::now() < until) {
    mf::msg::CoilTargets t;
    if (!reader.wait_for_data(50ms)) continue;
    while (reader.take(t)) (t.section_id() == 3 ? received : other)++;
  }
  // 1000 written in that second; the section filter (section_filter.hpp) lets the writer filter cheaply.
  EXPECT_GT(received, 900);
  EXPECT_EQ(other, 0);
}

// Fast DDS 2.9 adds and removes a remote reader's writer-side filter without the writer's lock, while the writer may
// be writing (common/dds/filter_gate.hpp): a writer that never stops writing lives through 150 filtered readers coming
// and going, and each of them gets its own mover's samples only.
TEST_F(ContractTest, AWriterLivesThroughFilteredReadersComingAndGoing) {
  Process publisher({test_bin_path("mf-dds-peer"), "publish-poses", std::to_string(test_domain_id())});
  ASSERT_TRUE(publisher.wait_for_output("publishing", 10s));
  mf::dds::Participant participant(options("test/filter-churn"));
  const auto filter = mf::dds::mover_filter(mf::dds::kPoseTopic, 1);
  int rounds = 0;
  for (; rounds < 150 && publisher.running(); ++rounds) {
    mf::dds::Reader<mf::msg::MoverPosePubSubType> reader(participant, mf::dds::kPoseTopic, nullptr, &filter);
    mf::msg::MoverPose pose;
    bool got = false;
    for (int i = 0; i < 100 && !got && publisher.running(); ++i) got = reader.wait_for_data(50ms) && reader.take(pose);
    if (!got) {
      const bool alive = publisher.running();
      FAIL() << "round " << rounds << ": "
             << (alive ? "no pose within 5 s" : "the writer died, " + mf::launch::describe_exit(publisher.wait(1s)))
             << "\n" << publisher.output();
    }
    EXPECT_EQ(pose.mover_id(), 1) << "round " << rounds;
  }
  EXPECT_EQ(rounds, 150) << "the writer died:\n" << publisher.output();
  ASSERT_TRUE(publisher.running()) << publisher.output();
  publisher.signal(SIGTERM);
  const int status = publisher.wait(10s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << publisher.output();
  EXPECT_TRUE(publisher.wait_for_output("skipped", 1s)) << publisher.output();
  std::printf("%s", publisher.output().c_str());
}

TEST_F(ContractTest, DeadWriterIsADeadlineMissAndAnEventWithinThreePeriods) {
  const auto domain = std::to_string(test_domain_id());
  mf::dds::Participant participant(options("test/events"));
  mf::dds::Reader<mf::msg::EventPubSubType> events(participant, mf::dds::kEventsTopic);
  Process watcher({test_bin_path("mf-dds-peer"), "watch-targets", domain});
  Process publisher({test_bin_path("mf-dds-peer"), "publish-targets", domain, "1"});
  ASSERT_TRUE(watcher.wait_for_output("receiving", 10s)) << watcher.output();
  std::this_thread::sleep_for(300ms);  // steady streaming
  // Anything from start-up is not what we measure; and a miss the watcher reported in the last second (a stall of
  // this host while streaming) holds its next report back to the second's end (RepeatLimiter, listeners.hpp), so
  // the writer dies only a second after the last one (seen once: the event 947 ms after the kill).
  mf::msg::Event e;
  auto last_report = std::chrono::steady_clock::now() - 2s;
  auto since_report = [&] { return std::chrono::steady_clock::now() - last_report; };
  do {
    while (events.take(e))
      if (e.kind() == mf::msg::EVENT_DEADLINE_MISSED && e.source() == "watcher") last_report = std::chrono::steady_clock::now();
    if (since_report() < 1100ms) std::this_thread::sleep_for(20ms);
  } while (since_report() < 1100ms);

  const int64_t killed_ns = mf::dds::wall_ns();
  const auto killed = std::chrono::steady_clock::now();
  publisher.signal(SIGKILL);
  bool seen = false;
  std::chrono::steady_clock::duration latency{};
  while (!seen && std::chrono::steady_clock::now() - killed < 2s) {
    if (!events.wait_for_data(20ms)) continue;
    while (events.take(e)) {
      if (e.kind() == mf::msg::EVENT_DEADLINE_MISSED && e.source() == "watcher" && e.stamp().measured_ns() >= killed_ns) {
        latency = std::chrono::steady_clock::now() - killed;
        seen = true;
        EXPECT_EQ(e.topic(), "mf/coil_targets");
        EXPECT_GE(e.count(), 1u);
      }
    }
  }
  ASSERT_TRUE(seen) << "no deadline event after the writer died";
  const auto deadline = 5ms;  // mf/coil_targets in deploy/topics.textproto
  EXPECT_LE(latency, 3 * deadline) << "event came "
                                   << std::chrono::duration_cast<std::chrono::microseconds>(latency).count() << " us after the kill";
  watcher.signal(SIGTERM);
  const int status = watcher.wait(10s);
  ASSERT_NE(status, -1) << watcher.output();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << mf::launch::describe_exit(status) << "\n" << watcher.output();
  EXPECT_NE(watcher.output().find("deadline misses: "), std::string::npos) << watcher.output();
  EXPECT_EQ(watcher.output().find("deadline misses: 0\n"), std::string::npos) << watcher.output();
}

TEST(ContractConstants, ArraySizesMatchTheNamedConstants) {
  EXPECT_EQ(mf::msg::MAX_COILS_PER_SECTION, mf::config::kMaxCoilsPerSection);
  EXPECT_EQ(mf::msg::MAX_DRIVES_PER_SECTION, mf::config::kMaxDrivesPerSection);
  EXPECT_EQ(mf::msg::CoilTargets().current_a().size(), mf::msg::MAX_COILS_PER_SECTION);
  EXPECT_EQ(mf::msg::CoilFeedback().measured_current_a().size(), mf::msg::MAX_COILS_PER_SECTION);
  EXPECT_EQ(mf::msg::CoilFeedback().drive_state().size(), mf::msg::MAX_DRIVES_PER_SECTION);
  EXPECT_EQ(mf::msg::LaserFrame().displacement_m().size(), mf::msg::LASER_HEADS);
}

TEST(ContractConstants, HighRateTypesAreFixedSize) {
  // Bounded types have a fixed maximum size: their payloads are preallocated and the 1 kHz path never allocates.
  EXPECT_TRUE(mf::msg::CameraFramePubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::LaserFramePubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::MoverPosePubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::SimTruthPubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::ReferencePubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::CoilTargetsPubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::CoilFeedbackPubSubType().is_bounded());
  EXPECT_TRUE(mf::msg::ControllerStatusPubSubType().is_bounded());
}

}  // namespace
}  // namespace mf::testing
