// What each service of an installation costs while the mover levitates (issue 17's budget): every service's CPU
// over MAGFLOOR_CPU_SECONDS (60 s by default) of levitation, the part its real-time threads ran, the stack's total,
// and whether it held (no shut-off in the window). In the same run, first, a bare Fast DDS relay: the latency
// probe's relay in ping mode (read mf/pose at 1 kHz, write mf/coil_targets) with the services' QoS profiles,
// stream port and real-time policy, and nothing of a service, writing to one reader and to two; each relay service
// (pose-fusion, planner, camera-gw) is shown against the bare relay with as many readers as its stream has in the
// stack, since every reader on shared memory costs the writer a push and a wake-up. CPU is the scheduler's own run
// time of every thread (/proc/PID/task/*/schedstat), in percent of one core. Each stack runs on a DDS domain and sensor port of its own.
#include <benchmark/benchmark.h>
#include <signal.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/launch/local_stack.hpp"
#include "common/launch/process_stats.hpp"
#include "controllerPubSubTypes.h"
#include "tests/support/process.hpp"
#include "tests/support/security.hpp"

namespace {

using namespace std::chrono_literals;

double seconds() {
  const char* s = std::getenv("MAGFLOOR_CPU_SECONDS");
  return s && *s ? std::atof(s) : 60.0;
}

int64_t wall_window_ns() { return static_cast<int64_t>(seconds() * 1e9); }

// The bare relay's CPU by its number of readers (1, 2).
std::map<int, double> g_bare_relay_pct;

// How many readers each relay service's 1 kHz stream has in a levitating stack (deploy/topics.textproto, the
// services among its readers): mf/pose the controller and the planner; mf/reference the controller;
// mf/sensor/camera pose-fusion.
const std::map<std::string, int> kRelayReaders{{"pose-fusion", 2}, {"planner/0", 1}, {"camera-gw", 1}};

struct Usage {
  double pct = 0, realtime_pct = 0;
};

// Every pid's CPU over the window, sampled at its start and end.
std::map<std::string, Usage> measure(const std::map<std::string, pid_t>& pids, int64_t window_ns) {
  std::map<std::string, mf::launch::ProcessSample> before;
  for (const auto& [name, pid] : pids)
    if (auto s = mf::launch::sample_process(pid)) before[name] = *s;
  const int64_t t0 = mf::dds::monotonic_ns();
  std::this_thread::sleep_for(std::chrono::nanoseconds(window_ns));
  const int64_t wall = mf::dds::monotonic_ns() - t0;
  std::map<std::string, Usage> out;
  for (const auto& [name, pid] : pids) {
    const auto after = mf::launch::sample_process(pid);
    if (!after || !before.count(name)) continue;
    out[name] = {mf::launch::cpu_percent(before[name].cpu_ns, after->cpu_ns, wall),
                 mf::launch::cpu_percent(before[name].realtime_cpu_ns, after->realtime_cpu_ns, wall)};
  }
  return out;
}

// Argument: the relay's readers (sinks).
void BM_BareFastDdsRelay(benchmark::State& state) {
  using mf::testing::Process;
  const std::string probe = mf::testing::test_bin_path("mf-latency-probe");
  const std::string domain = "213", secs = std::to_string(seconds() + 10);
  const int readers = static_cast<int>(state.range(0));
  for (auto _ : state) {
    mf::testing::clean_dds_shared_memory();
    std::vector<std::unique_ptr<Process>> sinks;
    for (int i = 0; i < readers; ++i)
      sinks.push_back(std::make_unique<Process>(std::vector<std::string>{probe, "sink", domain, secs, "3"}));
    Process relay({probe, "relay", domain, "ping"});
    for (auto& sink : sinks) sink->wait_for_output("ready", 20s);
    relay.wait_for_output("ready", 20s);
    Process source({probe, "source", domain, secs});
    std::this_thread::sleep_for(3s);  // streaming
    std::map<std::string, pid_t> pids{{"source", source.pid()}, {"relay", relay.pid()}};
    for (int i = 0; i < readers; ++i) pids["sink" + std::to_string(i)] = sinks[static_cast<size_t>(i)]->pid();
    const auto use = measure(pids, wall_window_ns());
    g_bare_relay_pct[readers] = use.at("relay").pct;
    state.counters["relay_pct"] = use.at("relay").pct;
    state.counters["source_pct"] = use.at("source").pct;
    state.counters["sink_pct"] = use.at("sink0").pct;
  }
}

// True once the controller of mover 0 says it levitates; false at the timeout.
bool wait_levitating(mf::dds::Reader<mf::msg::ControllerStatePubSubType>& states, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  mf::msg::ControllerState s;
  while (std::chrono::steady_clock::now() < until) {
    if (states.wait_for_data(100ms))
      while (states.take(s))
        if (s.levitating()) return true;
  }
  return false;
}

// `streams` not empty: with DDS Security on (issue 20), the 1 kHz streams' payloads protected so ("encrypt" or
// "sign"), identities made for the run; the benchmark's own reader is an observer.
void levitating_stack(benchmark::State& state, const std::string& installation, uint32_t domain,
                      const std::string& streams = "") {
  const bool secure = !streams.empty();
  const std::string security_dir = secure ? "/tmp/mf_cpu_bench_security_" + std::to_string(getpid()) : "";
  if (secure) mf::testing::make_security_dir(security_dir, installation, streams);
  for (auto _ : state) {
    mf::testing::clean_dds_shared_memory();
    std::vector<std::string> launch_args;
    if (secure) launch_args = {"--security-dir", security_dir};
    mf::launch::LocalStack stack({mf::testing::bin_path("magfloor-launch"),
                                  std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + installation + ".textproto",
                                  domain, static_cast<uint16_t>(53000 + domain), "/tmp/mf_cpu_bench_" + installation + ".log",
                                  launch_args});
    mf::dds::ParticipantOptions o;
    o.domain_id = domain;
    o.name = "bench/cpu";
    o.security_dir = security_dir;
    o.identity = "magfloor-soak";
    mf::dds::Participant participant(o);
    mf::dds::Reader<mf::msg::ControllerStatePubSubType> states(participant, mf::dds::kControllerStateTopic);
    auto pids = stack.services();
    if (pids.empty() || !wait_levitating(states, 90s)) {
      state.SkipWithError(("the stack did not levitate: " + stack.output().substr(0, 2000)).c_str());
      return;
    }
    std::this_thread::sleep_for(3s);  // settled, integrators on
    const auto use = measure(pids, wall_window_ns());
    // Held: still levitating at the end (a shut-off latches until a reset, and nobody resets here).
    bool held = true;
    mf::msg::ControllerState s;
    while (states.take(s)) held = held && s.levitating();
    double total = 0, realtime = 0;
    for (const auto& [name, u] : use) {
      state.counters[name] = u.pct;
      total += u.pct;
      realtime += u.realtime_pct;
    }
    state.counters["total"] = total;
    state.counters["realtime"] = realtime;
    state.counters["held"] = held ? 1 : 0;
    for (const auto& [relay, readers] : kRelayReaders) {
      const auto bare = g_bare_relay_pct.find(readers);
      if (use.count(relay) && bare != g_bare_relay_pct.end() && bare->second > 0)
        state.counters[relay + "/bare"] = use.at(relay).pct / bare->second;
    }
  }
  if (secure) std::filesystem::remove_all(security_dir);
}

void BM_LevitatingPrototype(benchmark::State& s) { levitating_stack(s, "prototype64-camera", 214); }
void BM_LevitatingMagFloor(benchmark::State& s) { levitating_stack(s, "magfloor-camera", 215); }
void BM_LevitatingPrototypeSecure(benchmark::State& s) { levitating_stack(s, "prototype64-camera", 216, "encrypt"); }
void BM_LevitatingPrototypeSecureSigned(benchmark::State& s) { levitating_stack(s, "prototype64-camera", 217, "sign"); }

}  // namespace

BENCHMARK(BM_BareFastDdsRelay)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_LevitatingPrototype)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_LevitatingMagFloor)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_LevitatingPrototypeSecure)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_LevitatingPrototypeSecureSigned)->Iterations(1)->Unit(benchmark::kSecond);
