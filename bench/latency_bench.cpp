// Pose -> coil target at the amplifier, across three processes (bench/latency/latency_probe_main.cpp: a pose
// source, a relay that runs the controller core's cycle on each pose, the amplifier's filtered reader), on one host
// (shared memory) and across three network namespaces (UDP over the test bed's bridge), beside a ping over the same
// hops (the relay computes nothing) and a bare 1 kHz clock_nanosleep loop's wake-up latency, all in one run.
// MAGFLOOR_LATENCY_SECONDS sets each measurement's length (60 s by default, issue 10); the namespaces need root.
// This machine is a shared VM: absolute tails measure it; the ratios to the ping and the bare loop measure us.
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"
#include "tests/support/process.hpp"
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

// Runs source -> relay -> sink, on one host or each in a namespace of its own; the sink's percentiles. `pin_cpu`
// >= 0 runs all three on that one core (taskset), as an operator gives the loop a core of its own (CPUAffinity= in
// the systemd units): on this VM a wake-up crossing to an idle core costs some 40 us (its halt exit), one on the
// same core some 7 us, and each hop wakes two threads.
void pipeline(benchmark::State& state, const std::string& relay_mode, bool across_hosts, int pin_cpu = -1) {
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
  auto on = [&](const std::string& host, std::vector<std::string> argv) {
    if (pin_cpu >= 0) argv.insert(argv.begin(), {"/usr/bin/taskset", "-c", std::to_string(pin_cpu)});
    return bed ? bed->on(host, argv, env) : argv;
  };
  const std::string probe = mf::testing::test_bin_path("mf-latency-probe");
  const std::string domain =
      std::to_string(200 + (across_hosts ? 1 : 0) + (relay_mode == "ping" ? 2 : 0) + (pin_cpu >= 0 ? 4 : 0));
  const std::string secs = std::to_string(seconds());
  for (auto _ : state) {
    mf::testing::clean_dds_shared_memory();
    Process sink(on("rack3", {probe, "sink", domain, secs, "3"}));
    Process relay(on("control", {probe, "relay", domain, relay_mode}));
    sink.wait_for_output("ready", 20s);
    relay.wait_for_output("ready", 20s);
    Process source(on("fusion", {probe, "source", domain, secs}));
    sink.wait(std::chrono::milliseconds(static_cast<int64_t>(seconds() * 1000) + 30000));
    const std::string out = sink.output();
    const auto at = out.find("latency_us ");
    double p50 = -1, p99 = -1, p999 = -1, n = 0;
    if (at != std::string::npos) std::istringstream(out.substr(at + 11)) >> p50 >> p99 >> p999 >> n;
    if (n == 0) state.SkipWithError(("no sample reached the sink: " + out).c_str());
    report(state, p50, p99, p999, n);
  }
}

void BM_PingOneHost(benchmark::State& s) { pipeline(s, "ping", false); }
void BM_PoseToTargetOneHost(benchmark::State& s) { pipeline(s, "controller", false); }
void BM_PingOneHostOneCore(benchmark::State& s) { pipeline(s, "ping", false, 1); }
void BM_PoseToTargetOneHostOneCore(benchmark::State& s) { pipeline(s, "controller", false, 1); }
void BM_PingAcrossHosts(benchmark::State& s) { pipeline(s, "ping", true); }
void BM_PoseToTargetAcrossHosts(benchmark::State& s) { pipeline(s, "controller", true); }

}  // namespace

BENCHMARK(BM_BareLoopWakeUp)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PingOneHost)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PoseToTargetOneHost)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PingOneHostOneCore)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PoseToTargetOneHostOneCore)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PingAcrossHosts)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_PoseToTargetAcrossHosts)->Iterations(1)->Unit(benchmark::kSecond);
