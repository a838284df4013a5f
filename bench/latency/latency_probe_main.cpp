// The processes of the latency benchmark (bench/latency_bench.cpp), each on its own host or all on one:
//   mf-latency-probe source DOMAIN SECONDS           mf/pose at 1 kHz, stamped at the write
//   mf-latency-probe relay DOMAIN controller|ping     on each pose: the controller core's cycle (MagFloor, 768 coils)
//                                                      or nothing (ping, the bare relay of the CPU budget
//                                                      benchmark), then mf/coil_targets carrying the pose's stamp
//   mf-latency-probe sink DOMAIN SECONDS SECTION      the amplifier's side: its section's targets (content filter);
//                                                      prints "latency_us p50 p99 p999 samples" on exit
// Every process uses the services' own readers, writers, QoS profiles and real-time set-up: a loop woken by the
// receive thread that hands it the newest sample (common/dds/latest_sample.hpp), as the controller's is.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/levitating_controller.hpp"
#include "coilsPubSubTypes.h"
#include "common/dds/clock.hpp"
#include "common/dds/latest_sample.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/realtime/wakeup.hpp"
#include "posePubSubTypes.h"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::unique_ptr<mf::dds::Participant> participant(uint32_t domain, const char* name) {
  mf::dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = name;
  if (const char* p = std::getenv("MAGFLOOR_DDS_PROFILE"); p && *p) o.profile = p;
  mf::dds::use_tool_identity(o, name);  // the bench gives each probe the identity of the service it stands in for
  return std::make_unique<mf::dds::Participant>(o);
}

// As a service does once its entities are made (common/service/runtime.cpp): the stream port's receive thread
// feeds the loop, DDS's other threads are helpers, and the calling thread is the loop.
void go_realtime(const mf::dds::Participant& p) {
  auto& policy = mf::realtime::ThreadPolicy::instance();
  for (const pid_t tid : p.stream_threads()) policy.place(tid, "dds-stream", mf::realtime::ThreadClass::kFeed);
  policy.settle_unplaced();
  policy.enter("probe-loop", mf::realtime::ThreadClass::kLoop);
}

int source(uint32_t domain, double seconds) {
  auto p = participant(domain, "latency/source");
  mf::dds::Writer<mf::msg::MoverPosePubSubType> writer(*p, mf::dds::kPoseTopic);
  writer.wait_for_readers(1, std::chrono::seconds(10));
  go_realtime(*p);
  std::printf("ready\n");
  std::fflush(stdout);
  mf::msg::MoverPose pose{};
  pose.valid(true);
  pose.pose_in_global().z_m(0.006);
  mf::realtime::PeriodicTimer timer(1'000'000);
  const auto n = static_cast<uint32_t>(seconds * 1000 + 2000);  // the sink's window, with a second either side
  for (uint32_t i = 1; i <= n && !g_stop; ++i) {
    timer.wait_next();
    pose.frame_number(i);
    const int64_t now = mf::dds::wall_ns();
    pose.stamp().measured_ns(now);
    pose.stamp().published_ns(now);
    writer.write(pose);
  }
  return 0;
}

int relay(uint32_t domain, bool with_controller) {
  auto p = participant(domain, "latency/relay");
  mf::realtime::Wakeup arrived;
  mf::dds::LatestSample<mf::msg::MoverPosePubSubType> poses(*p, mf::dds::kPoseTopic, nullptr, nullptr,
                                                            [&] { arrived.post(); });
  mf::dds::Writer<mf::msg::CoilTargetsPubSubType> targets(*p, mf::dds::kCoilTargetsTopic);
  mf::bench::LevitatingController controller(false);  // the controller benchmark's set-up
  go_realtime(*p);
  std::printf("ready\n");
  std::fflush(stdout);
  mf::msg::MoverPose pose{};
  mf::msg::CoilTargets out{};
  out.section_id(3);
  out.enable(true);
  out.coil_count(96);
  while (!g_stop) {
    if (!arrived.wait_for(std::chrono::milliseconds(100)) || !poses.take(pose)) continue;
    if (with_controller) {
      const auto& o = controller.cycle();
      for (int i = 0; i < 96; ++i) out.current_a()[i] = static_cast<float>(o.allocation.current_a[i % o.allocation.current_a.size()]);
    }
    out.cycle(pose.frame_number());
    out.stamp().measured_ns(pose.stamp().published_ns());
    out.stamp().published_ns(mf::dds::wall_ns());
    targets.write(out);
  }
  return 0;
}

int sink(uint32_t domain, double seconds, unsigned section) {
  auto p = participant(domain, "latency/sink");
  const auto filter = mf::dds::section_filter(mf::dds::kCoilTargetsTopic, section);
  mf::realtime::Wakeup arrived;
  mf::dds::LatestSample<mf::msg::CoilTargetsPubSubType> targets(*p, mf::dds::kCoilTargetsTopic, nullptr, &filter,
                                                                [&] { arrived.post(); });
  go_realtime(*p);
  std::printf("ready\n");
  std::fflush(stdout);
  std::vector<double> latency_us;
  latency_us.reserve(static_cast<size_t>(seconds * 1000 + 100));
  mf::msg::CoilTargets t{};
  // From the first sample, `seconds` of samples.
  int64_t end_ns = 0;
  while (!g_stop && (end_ns == 0 || mf::dds::wall_ns() < end_ns)) {
    if (!arrived.wait_for(std::chrono::milliseconds(100)) || !targets.take(t)) continue;
    const int64_t now = mf::dds::wall_ns();
    if (end_ns == 0) end_ns = now + static_cast<int64_t>(seconds * 1e9);
    latency_us.push_back(static_cast<double>(now - t.stamp().measured_ns()) * 1e-3);
  }
  std::sort(latency_us.begin(), latency_us.end());
  auto at = [&](double q) { return latency_us.empty() ? -1.0 : latency_us[static_cast<size_t>(q * static_cast<double>(latency_us.size() - 1))]; };
  std::printf("latency_us %.1f %.1f %.1f %zu\n", at(0.5), at(0.99), at(0.999), latency_us.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  if (argc < 4) {
    std::fprintf(stderr, "usage: mf-latency-probe source|relay|sink DOMAIN ARG [SECTION]\n");
    return 2;
  }
  const std::string mode = argv[1];
  const auto domain = static_cast<uint32_t>(std::atoi(argv[2]));
  if (mode == "source") return source(domain, std::atof(argv[3]));
  if (mode == "relay") return relay(domain, std::string(argv[3]) == "controller");
  if (mode == "sink") return sink(domain, std::atof(argv[3]), argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 3);
  return 2;
}
