// A helper process for the DDS tests: echoes every contract topic, publishes a stream, or watches one.
//   mf-dds-peer echo DOMAIN
//   mf-dds-peer publish-targets DOMAIN [SECTIONS]     CoilTargets at 1 kHz for sections 0..SECTIONS-1
//   mf-dds-peer intrude-targets DOMAIN [SECTIONS]     the same, numbered from kIntruderCycle: an amplifier that
//                                                     applied one reports that cycle (security_test)
//   mf-dds-peer watch-targets DOMAIN                  a reader with deadline, reporting on mf/events
//   mf-dds-peer publish-poses DOMAIN                  MoverPose for movers 0 and 1 as fast as it can write
//   mf-dds-peer announce-shm DOMAIN PORT              a participant on shared memory alone that announces itself
//                                                     to shared-memory port PORT for 0.25 s, then leaves
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "common/realtime/thread_policy.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/event_publisher.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "tests/dds/samples.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

struct EchoBase {
  virtual ~EchoBase() = default;
  virtual void pump() = 0;
};

template <class PubSubT>
struct Echo : EchoBase {
  Echo(mf::dds::Participant& p, const mf::dds::TopicSpec& spec)
      : reader(p, spec), writer(p, mf::testing::echo_of(spec, echo_name)) {}
  void pump() override {
    typename PubSubT::type sample;
    while (reader.take(sample)) writer.write(sample);
  }
  std::string echo_name;
  mf::dds::Reader<PubSubT> reader;
  mf::dds::Writer<PubSubT> writer;
};

int run_echo(mf::dds::Participant& p) {
  std::vector<std::unique_ptr<EchoBase>> echoes;
  mf::testing::for_each_topic([&]<class PubSubT>(const mf::dds::TopicSpec& spec) {
    echoes.push_back(std::make_unique<Echo<PubSubT>>(p, spec));
  });
  std::printf("echo ready\n");
  std::fflush(stdout);
  while (!g_stop) {
    for (auto& e : echoes) e->pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return 0;
}

constexpr uint64_t kIntruderCycle = 1'000'000'000'000;  // far past any controller's cycle count

int run_publish_targets(mf::dds::Participant& p, int sections, uint64_t first_cycle) {
  mf::dds::Writer<mf::msg::CoilTargetsPubSubType> writer(p, mf::dds::kCoilTargetsTopic);
  mf::msg::CoilTargets sample;
  mf::testing::fill(sample, 0);
  std::ostringstream guid;
  guid << p.get()->guid().guidPrefix;
  std::printf("publishing as participant %s\n", guid.str().c_str());
  std::fflush(stdout);
  auto next = std::chrono::steady_clock::now();
  for (uint64_t cycle = 0; !g_stop; ++cycle) {
    sample.cycle(first_cycle + cycle);
    for (int s = 0; s < sections; ++s) {
      // A pattern of its own for every section: 0.1 A * (section + 1) + 1 mA * coil.
      sample.section_id(static_cast<uint16_t>(s));
      // Like a controller that re-enables after a shut-off: enable drops for one cycle every 0.5 s, so a section
      // that went fail-safe (a stall of this shared machine) comes back.
      sample.enable(cycle % 500 != 0);
      for (int i = 0; i < sample.coil_count(); ++i)
        sample.current_a()[i] = static_cast<float>(0.1 * (s + 1) + 0.001 * i);
      writer.write(sample);
    }
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
  return 0;
}

// A writer that is always writing, for the test of filtered readers that come and go (filter_gate.hpp): it prints
// how many writes its gate skipped when it stops, so the test knows it lived through every change.
int run_publish_poses(mf::dds::Participant& p) {
  mf::dds::Writer<mf::msg::MoverPosePubSubType> writer(p, mf::dds::kPoseTopic);
  mf::msg::MoverPose sample;
  mf::testing::fill(sample, 0);
  std::printf("publishing\n");
  std::fflush(stdout);
  uint64_t written = 0;
  for (uint64_t k = 0; !g_stop; ++k) {
    sample.mover_id(static_cast<uint16_t>(k & 1));
    sample.frame_number(static_cast<uint32_t>(k));
    written += writer.write(sample) ? 1 : 0;
  }
  std::printf("written %llu, skipped %llu\n", static_cast<unsigned long long>(written),
              static_cast<unsigned long long>(writer.skipped()));
  std::fflush(stdout);
  return 0;
}

int run_watch_targets(mf::dds::Participant& p) {
  mf::dds::EventPublisher events(p, "watcher");
  mf::dds::Reader<mf::msg::CoilTargetsPubSubType> reader(p, mf::dds::kCoilTargetsTopic, &events);
  mf::msg::CoilTargets sample;
  bool first = true;
  // The stream's deadline, checked every period: a dead writer is a miss within two.
  const auto period = std::chrono::nanoseconds(static_cast<int64_t>(mf::dds::kCoilTargetsTopic.deadline_s * 1e9));
  while (!g_stop) {
    if (reader.wait_for_data(period) && reader.take_latest(sample) && first) {
      std::printf("receiving\n");
      std::fflush(stdout);
      first = false;
    }
    reader.check_deadline(mf::dds::monotonic_ns());
  }
  std::printf("deadline misses: %llu\n", static_cast<unsigned long long>(reader.health().deadline_missed));
  std::fflush(stdout);  // before the participant's teardown, so the line is there whatever happens in it
  return 0;
}
}  // namespace

// Its first message to the port's owner, and its segment gone when it leaves: what a participant that fails at once
// does (transport_spin_test).
int run_announce_shm(uint32_t domain, uint32_t port) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::DomainParticipantQos qos;
  qos.name("peer/announce-shm");
  qos.transport().use_builtin_transports = false;
  auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
  qos.transport().user_transports.push_back(shm);
  eprosima::fastdds::rtps::LocatorList own;
  std::unique_ptr<eprosima::fastdds::rtps::TransportInterface>(shm->create_transport())->getDefaultUnicastLocators(own, port);
  qos.wire_protocol().builtin.initialPeersList.push_back(*own.begin());
  qos.wire_protocol().builtin.metatrafficMulticastLocatorList.clear();
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  auto* participant = factory->create_participant(domain, qos);
  if (!participant) {
    std::fprintf(stderr, "could not create the participant\n");
    return 1;
  }
  // Its first announcements go out at once (a tenth of a second apart). It leaves before its own shared-memory
  // watchdog's second look at the port, a second after its first: the owner is stopped, so the owner's listener has
  // not moved its counter since, and the watchdog would condemn the port (Fast DDS 2.9, SharedMemGlobal's
  // update_status_all_listeners) and the scene the test sets would not be set.
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  factory->delete_participant(participant);
  std::printf("announced to port %u and left\n", port);
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: mf-dds-peer echo|publish-targets|intrude-targets|watch-targets|publish-poses DOMAIN [SECTIONS] | announce-shm DOMAIN PORT\n");
    return 2;
  }
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  const std::string mode = argv[1];
  if (mode == "announce-shm" && argc > 3)
    return run_announce_shm(static_cast<uint32_t>(std::atoi(argv[2])), static_cast<uint32_t>(std::strtoul(argv[3], nullptr, 10)));
  mf::dds::ParticipantOptions options;
  options.domain_id = static_cast<uint32_t>(std::atoi(argv[2]));
  options.name = "peer/" + mode;
  if (const char* profile = std::getenv("MAGFLOOR_TEST_DDS_PROFILE"); profile && *profile) options.profile = profile;
  mf::dds::use_tool_identity(options, "tests");
  try {
    mf::dds::Participant participant(options);
    if (mode == "echo") return run_echo(participant);
    if (mode == "publish-targets" || mode == "intrude-targets") {
      // It stands in for the controller: scheduled like one (common/realtime/thread_policy.hpp).
      mf::realtime::ThreadPolicy::instance().settle_unplaced();
      mf::realtime::ThreadPolicy::instance().enter("peer-targets", mf::realtime::ThreadClass::kLoop);
      return run_publish_targets(participant, argc > 3 ? std::atoi(argv[3]) : 1,
                                 mode == "intrude-targets" ? kIntruderCycle : 0);
    }
    if (mode == "watch-targets") return run_watch_targets(participant);
    if (mode == "publish-poses") return run_publish_poses(participant);
  } catch (const mf::dds::DdsError& e) {
    std::fprintf(stderr, "mf-dds-peer: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
  return 2;
}
