// Pose -> coil target at the amplifier, across three processes (bench/latency/latency_probe_main.cpp: a pose
// source, a relay that runs the controller core's cycle on each pose, the amplifier's filtered reader), on one host
// (shared memory, the services' real-time policy: every loop and feed on the real-time core) and across three
// network namespaces (UDP over the test bed's bridge), beside a ping over the same hops (the relay computes
// nothing), a bare 1 kHz clock_nanosleep loop's wake-up latency, and a peer DDS: Cyclone DDS's ddsperf 1 kHz
// ping/pong round trip on loopback (Debian's cyclonedds-tools; two hops, as source -> relay -> sink), all in one
// run. MAGFLOOR_LATENCY_SECONDS sets each measurement's length (60 s by default); the namespaces need root. This
// machine is a shared VM: absolute tails measure it; the ratios to the ping and the bare loop measure us.
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <time.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"
#include "tests/support/process.hpp"
#include "tests/support/security.hpp"
#include "tests/support/testbed.hpp"

namespace {

using namespace std::chrono_literals;

double seconds() {
  const char* s = std::getenv("MAGFLOOR_LATENCY_SECONDS");
  return s && *s ? std::atof(s) : 60.0;
}

void report(benchmark::State& state, double p50, double p99, double p999, double n) {
  state.counters["p50_us"] = p50;
  state.counters["p99_us"] = p99;
  state.counters["p99.9_us"] = p999;
  state.counters["samples"] = n;
}

void BM_BareLoopWakeUp(benchmark::State& state) {
  for (auto _ : state) {
    mf::realtime::ThreadPolicy::instance().enter("bare-loop", mf::realtime::ThreadClass::kLoop);
    std::vector<double> late_us;
    const auto n = static_cast<size_t>(seconds() * 1000);
    late_us.reserve(n);
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    for (size_t i = 0; i < n; ++i) {
      next.tv_nsec += 1'000'000;
      if (next.tv_nsec >= 1'000'000'000) next.tv_nsec -= 1'000'000'000, ++next.tv_sec;
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      late_us.push_back(static_cast<double>((now.tv_sec - next.tv_sec) * 1'000'000'000 + (now.tv_nsec - next.tv_nsec)) * 1e-3);
    }
    std::sort(late_us.begin(), late_us.end());
    report(state, late_us[n / 2], late_us[n * 99 / 100], late_us[n * 999 / 1000], static_cast<double>(n));
    mf::realtime::ThreadPolicy::instance().enter("bench", mf::realtime::ThreadClass::kHelper);
  }
}

// Runs source -> relay -> sink, on one host or each in a namespace of its own; the sink's percentiles.
// `secure`: with DDS Security on (issue 20), each probe with the identity of the service it stands in for.
void pipeline(benchmark::State& state, const std::string& relay_mode, bool across_hosts, bool secure = false) {
  using mf::testing::Process;
  std::unique_ptr<mf::testing::TestBed> bed;
  std::vector<std::string> env;
  if (across_hosts) {
    try {
      bed = std::make_unique<mf::testing::TestBed>(std::vector<std::string>{"fusion", "control", "rack3"});
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    env = {"MAGFLOOR_DDS_PROFILE=magfloor_lan"};
  }
  const std::string security_dir = secure ? "/tmp/mf_latency_security_" + std::to_string(getpid()) : "";
  if (secure) mf::testing::make_security_dir(security_dir);
  auto on = [&](const std::string& host, std::vector<std::string> argv) { return bed ? bed->on(host, argv, env) : argv; };
  auto as = [&](const std::string& identity, std::vector<std::string> argv) {
    return secure ? mf::testing::with_identity(security_dir, identity, argv) : argv;
  };
  const std::string probe = mf::testing::test_bin_path("mf-latency-probe");
  const std::string domain =
      std::to_string(200 + (across_hosts ? 1 : 0) + (relay_mode == "ping" ? 2 : 0) + (secure ? 4 : 0));
  const std::string secs = std::to_string(seconds());
  for (auto _ : state) {
    mf::testing::clean_dds_shared_memory();
    Process sink(on("rack3", as("amplifier/0", {probe, "sink", domain, secs, "3"})));
    Process relay(on("control", as("controller/0", {probe, "relay", domain, relay_mode})));
    sink.wait_for_output("ready", 20s);
    relay.wait_for_output("ready", 20s);
    Process source(on("fusion", as("pose-fusion", {probe, "source", domain, secs})));
    sink.wait(std::chrono::milliseconds(static_cast<int64_t>(seconds() * 1000) + 30000));
    const std::string out = sink.output();
    const auto at = out.find("latency_us ");
    double p50 = -1, p99 = -1, p999 = -1, n = 0;
    if (at != std::string::npos) std::istringstream(out.substr(at + 11)) >> p50 >> p99 >> p999 >> n;
    if (n == 0) state.SkipWithError(("no sample reached the sink: " + out).c_str());
    report(state, p50, p99, p999, n);
  }
  if (secure) std::filesystem::remove_all(security_dir);
}

void BM_PingOneHost(benchmark::State& s) { pipeline(s, "ping", false); }
void BM_PoseToTargetOneHost(benchmark::State& s) { pipeline(s, "controller", false); }
void BM_PoseToTargetOneHostSecure(benchmark::State& s) { pipeline(s, "controller", false, true); }
void BM_PingAcrossHosts(benchmark::State& s) { pipeline(s, "ping", true); }
void BM_PoseToTargetAcrossHosts(benchmark::State& s) { pipeline(s, "controller", true); }

// Cyclone DDS's ddsperf: pong, and ping at 1 kHz, on loopback only (a configuration of its own with the loopback
// interface and unicast peers: nothing leaves the host). It prints a line a second with that second's round-trip
// percentiles; the rows are their medians over the run.
void BM_DdsperfRoundTripOneHost(benchmark::State& state) {
  using mf::testing::Process;
  const std::string config = "/tmp/mf_ddsperf_" + std::to_string(getpid()) + ".xml";
  std::ofstream(config) << "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
                           "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
                           "<ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
                           "</Discovery></Domain></CycloneDDS>";
  setenv("CYCLONEDDS_URI", ("file://" + config).c_str(), 1);
  const std::string secs = std::to_string(static_cast<int>(seconds()));
  for (auto _ : state) {
    Process pong({"/usr/bin/ddsperf", "-i", "207", "-D", std::to_string(static_cast<int>(seconds()) + 5), "pong"});
    std::this_thread::sleep_for(std::chrono::seconds(1));
    Process ping({"/usr/bin/ddsperf", "-i", "207", "-D", secs, "ping", "1000Hz"});
    ping.wait(std::chrono::milliseconds(static_cast<int64_t>(seconds() * 1000) + 20000));
    // "... size 12 mean 26.7us min 13.3us 50% 19.4us 90% 42.3us 99% 117.2us max 251.0us cnt 997"
    std::vector<double> p50, p99;
    std::istringstream out(ping.output());
    std::string line;
    while (std::getline(out, line)) {
      const auto a = line.find(" 50% "), b = line.find(" 99% ");
      if (a == std::string::npos || b == std::string::npos || line.find(" cnt ") == std::string::npos) continue;
      p50.push_back(std::atof(line.c_str() + a + 5));
      p99.push_back(std::atof(line.c_str() + b + 5));
    }
    if (p50.empty()) {
      state.SkipWithError(("ddsperf printed no round trips: " + ping.output().substr(0, 500)).c_str());
      break;
    }
    std::sort(p50.begin(), p50.end());
    std::sort(p99.begin(), p99.end());
    state.counters["p50_us"] = p50[p50.size() / 2];
    state.counters["p99_us"] = p99[p99.size() / 2];
    state.counters["seconds"] = static_cast<double>(p50.size());
  }
  unsetenv("CYCLONEDDS_URI");
  std::remove(config.c_str());
}

}  // namespace

BENCHMARK(BM_BareLoopWakeUp)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PingOneHost)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PoseToTargetOneHost)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PoseToTargetOneHostSecure)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_DdsperfRoundTripOneHost)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PingAcrossHosts)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PoseToTargetAcrossHosts)->Iterations(1)->Unit(benchmark::kSecond);
