// The writers the spy and recorder tests watch, in their own process:
//   mf-spy-peer pose DOMAIN RATE_HZ SECONDS [MATCH_S]
//                                              mf/pose at RATE_HZ, values a function of the frame number; with
//                                              MATCH_S, waits that long for a reader (a recorder taps a topic only
//                                              once it has seen its writer, so its tap can come seconds after)
//   mf-spy-peer probe DOMAIN RATE_HZ SECONDS   mf/probe/status, a type the spy is not compiled with
//   mf-spy-peer runs DOMAIN                    mf/pose at 1 kHz and two planner runs with log_run set
//   mf-spy-peer lossy DOMAIN RATE_HZ SECONDS   mf/pose at RATE_HZ, and on mf/events every 200 ms the samples two
//                                              services' readers of it lost (controller/0 17, planner/0 5)
// Prints "ready" once matched or after 1 s, and "published N" at the end.
#include <signal.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "common/dds/clock.hpp"
#include "common/dds/writer.hpp"
#include "posePubSubTypes.h"
#include "probePubSubTypes.h"
#include "probeTypeObject.h"
#include "referencePubSubTypes.h"
#include "systemPubSubTypes.h"
#include "tests/dds/spy_values.hpp"

namespace {

struct Ticker {
  explicit Ticker(double rate_hz) : period_ns(static_cast<int64_t>(1e9 / rate_hz)) { clock_gettime(CLOCK_MONOTONIC, &next); }
  void wait() {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1'000'000'000) next.tv_nsec -= 1'000'000'000, ++next.tv_sec;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  int64_t period_ns;
  timespec next{};
};

std::unique_ptr<mf::dds::Participant> make_participant(uint32_t domain) {
  mf::dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "spy-peer";
  return std::make_unique<mf::dds::Participant>(o);
}

int publish_pose(mf::dds::Participant& p, double rate_hz, double seconds, double match_s) {
  mf::dds::Writer<mf::msg::MoverPosePubSubType> writer(p, mf::dds::kPoseTopic);
  // A reader that exists first gets the first sample: it was made knowing this writer, so once the writer has
  // matched it both sides have.
  const bool matched = writer.wait_for_readers(1, std::chrono::milliseconds(static_cast<int64_t>(match_s * 1000)));
  std::printf("ready (%s)\n", matched ? "a reader matched" : "no reader yet");
  std::fflush(stdout);
  Ticker tick(rate_hz);
  const auto n = static_cast<uint32_t>(rate_hz * seconds);
  for (uint32_t i = 1; i <= n; ++i) {
    writer.write(mf::testing::pose_sample(i, mf::dds::wall_ns()));
    tick.wait();
  }
  // A best-effort reader refuses a sample whose writer it has already unmatched (Fast DDS 2.9,
  // StatelessReader::acceptMsgFrom), and the participant's leave notice reaches it on another port and thread than
  // the data: leaving 1 ms after the last sample lost that sample at a recorder a busy host had held back (1 in 31
  // fresh clones). A publisher of the stack does not stop mid-stream; this one stays half a second so the test is of
  // the recorder.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::printf("published %u\n", n);
  return 0;
}

int publish_probe(mf::dds::Participant& p, double rate_hz, double seconds) {
  registerprobeTypes();
  auto* topic = p.topic<mf::probe::FutureStatusPubSubType>("mf/probe/status");
  eprosima::fastdds::dds::DataWriterQos qos = eprosima::fastdds::dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  auto* writer = p.publisher()->create_datawriter(topic, qos);
  if (!writer) return 1;
  std::printf("ready\n");
  std::fflush(stdout);
  Ticker tick(rate_hz);
  const auto n = static_cast<uint32_t>(rate_hz * seconds);
  for (uint32_t i = 1; i <= n; ++i) {
    auto sample = mf::testing::probe_sample(i);
    writer->write(&sample);
    tick.wait();
  }
  std::printf("published %u\n", n);
  p.publisher()->delete_datawriter(writer);
  return 0;
}

// Two runs of 2 s with log_run set (run ids 1 and 2), 1 s apart, mf/pose at 1 kHz throughout.
int publish_runs(mf::dds::Participant& p) {
  mf::dds::Writer<mf::msg::MoverPosePubSubType> pose(p, mf::dds::kPoseTopic);
  mf::dds::Writer<mf::msg::PlannerStatePubSubType> state(p, mf::dds::kPlannerStateTopic);
  mf::msg::PlannerState s{};
  auto set = [&](uint32_t run, bool log) {
    s.run_id(run);
    s.log_run(log);
    state.write(s);
  };
  std::printf("ready\n");
  std::fflush(stdout);
  set(0, false);
  Ticker tick(1000);
  uint32_t i = 0;
  auto run_for = [&](int ms) {
    for (int k = 0; k < ms; ++k, tick.wait()) pose.write(mf::testing::pose_sample(++i, mf::dds::wall_ns()));
  };
  run_for(1000);
  set(1, true);
  run_for(2000);
  set(1, false);
  run_for(1000);
  set(2, true);
  run_for(2000);
  set(2, false);
  run_for(1000);
  std::printf("published %u\n", i);
  return 0;
}

// What a service's SAMPLE_LOST listener reports (common/dds/listeners.hpp): its running total for the topic.
mf::msg::Event lost_event(const std::string& source, uint32_t count) {
  mf::msg::Event e{};
  e.stamp().measured_ns(mf::dds::wall_ns());
  e.stamp().published_ns(e.stamp().measured_ns());
  e.source(source);
  e.severity(mf::msg::SEVERITY_WARNING);
  e.kind(mf::msg::EVENT_SAMPLE_LOST);
  e.mover_id(0);
  e.section_id(-1);
  e.topic(std::string(mf::dds::kPoseTopic.name));
  e.count(count);
  e.text("lost samples on mf/pose");
  return e;
}

int publish_lossy(mf::dds::Participant& p, double rate_hz, double seconds) {
  mf::dds::Writer<mf::msg::MoverPosePubSubType> pose(p, mf::dds::kPoseTopic);
  mf::dds::Writer<mf::msg::EventPubSubType> events(p, mf::dds::kEventsTopic);
  std::printf("ready\n");
  std::fflush(stdout);
  Ticker tick(rate_hz);
  const auto n = static_cast<uint32_t>(rate_hz * seconds);
  const auto every = std::max<uint32_t>(1, static_cast<uint32_t>(rate_hz * 0.2));
  for (uint32_t i = 1; i <= n; ++i) {
    pose.write(mf::testing::pose_sample(i, mf::dds::wall_ns()));
    if (i % every == 1) {
      events.write(lost_event("controller/0", 17));
      events.write(lost_event("planner/0", 5));
    }
    tick.wait();
  }
  std::printf("published %u\n", n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: mf-spy-peer pose|probe|runs|lossy DOMAIN [RATE_HZ SECONDS [MATCH_S]]\n");
    return 2;
  }
  const std::string mode = argv[1];
  auto p = make_participant(static_cast<uint32_t>(std::atoi(argv[2])));
  const double rate = argc > 3 ? std::atof(argv[3]) : 1000;
  const double seconds = argc > 4 ? std::atof(argv[4]) : 10;
  const double match_s = argc > 5 ? std::atof(argv[5]) : 1;
  if (mode == "pose") return publish_pose(*p, rate, seconds, match_s);
  if (mode == "probe") return publish_probe(*p, rate, seconds);
  if (mode == "runs") return publish_runs(*p);
  if (mode == "lossy") return publish_lossy(*p, rate, seconds);
  return 2;
}
