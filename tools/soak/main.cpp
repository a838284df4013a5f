// magfloor-soak (./magfloor soak --minutes N): leaves an installation levitating for N minutes the way an engineer
// leaves a floor overnight with colleagues poking at it, and says whether it held. It brings the installation up
// with magfloor-launch on a DDS domain and sensor port of its own, waits for the mover to levitate, sends a goal or
// a shape with magfloorctl every 30 s, runs the spy, the recorder and `magfloorctl status` against it every minute
// (they join and leave the domain), and at the end reports the shut-offs and section fail-safes, the longest pose
// gap, every loop's per-cycle lateness (p50, p99, max) from mf/service/loop, and every service's resident memory
// when it first levitated, after the first minute and at the end, with its CPU over the soak; beside them, how late
// a witness thread on a CPU without loops woke (a stall of the host itself). The pass criteria:
// common/diagnostics/soak_report.hpp. Exit codes: 0 passed, 1 failed, 2 it could not start.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "common/config/loader.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/diagnostics/soak_report.hpp"
#include "common/launch/local_stack.hpp"
#include "common/launch/process_stats.hpp"
#include "common/launch/realtime_cores.hpp"
#include "common/launch/spawn.hpp"
#include "common/realtime/host_stall_probe.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/service/fastdds_log.hpp"
#include "controllerPubSubTypes.h"
#include "systemPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

constexpr int kCoreWitnessPriority = 99;
constexpr int64_t kCoreStallNs = 500'000;  // a loops' core held this long is kept as a stall

struct Options {
  std::string installation = "prototype64-camera";
  double minutes = 60;
  uint32_t domain = 91;
  std::string out;  // the report as JSON here, too
  std::string bin_dir;
};

std::string own_bin_dir() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "." : exe.parent_path().string();
}

// A tool run to its end (a bounded time), as a colleague would run it; its exit status and output.
struct ToolRun {
  int status = -1;
  std::string output;
  bool ok() const { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }
};

ToolRun run_tool(const std::vector<std::string>& argv, std::chrono::seconds timeout, std::chrono::seconds stop_after = 0s) {
  static int counter = 0;
  const std::string log = "/tmp/mf_soak_tool_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".log";
  ToolRun r;
  const pid_t pid = mf::launch::spawn_process(argv, {log, false});
  if (stop_after > 0s) {  // a tool that runs until stopped (the recorder): Ctrl-C after a while
    std::this_thread::sleep_for(stop_after);
    ::kill(pid, SIGINT);
  }
  if (auto s = mf::launch::wait_for_exit(pid, timeout)) r.status = *s;
  else r.status = mf::launch::stop_process(pid, 2s);
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), {});
  std::remove(log.c_str());
  return r;
}

class Soak {
 public:
  Soak(const Options& o, const std::string& installation_file, const std::vector<int>& realtime_cpus)
      : o_(o),
        stack_({o.bin_dir + "/magfloor-launch", installation_file, o.domain, static_cast<uint16_t>(54000 + o.domain),
                "/tmp/mf_soak_" + std::to_string(getpid()) + ".log", {}}),
        participant_(participant_options(o)),
        states_(participant_, mf::dds::kControllerStateTopic),
        events_(participant_, mf::dds::kEventsTopic),
        loops_(participant_, mf::dds::kLoopReportTopic),
        realtime_cpus_(realtime_cpus) {
    for (int cpu : realtime_cpus_)
      core_witnesses_.push_back(std::make_unique<mf::realtime::HostStallProbe>(
          mf::realtime::HostStallProbeOptions{cpu, kCoreWitnessPriority, kCoreStallNs}));
    report_.installation = o.installation;
  }

  int run() {
    pids_ = stack_.services();
    if (pids_.empty() || !wait_levitating(120s)) {
      std::fprintf(stderr, "magfloor-soak: %s did not levitate; its log:\n%s\n", o_.installation.c_str(),
                   stack_.output().c_str());
      return 2;
    }
    std::printf("soak: %s levitates on DDS domain %u; %g minutes from now\n", o_.installation.c_str(), o_.domain,
                o_.minutes);
    std::fflush(stdout);
    drain_events();  // the start-up's own events are not the soak's
    cpu_start_ns_ = mf::dds::monotonic_ns();
    record([this](mf::diagnostics::SoakMemory& m, const mf::launch::ProcessSample& s) {
      m.levitating_kb = s.rss_kb;
      cpu_at_start_[m.instance] = s;
    });
    const auto start = std::chrono::steady_clock::now();
    const auto end = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(o_.minutes * 60));
    auto next_motion = start + 5s, next_diagnostics = start + 10s;
    bool settled = false;
    int motion = 0;
    while (!g_stop && std::chrono::steady_clock::now() < end) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_motion) {
        move(motion++);
        next_motion += 30s;
      }
      if (now >= next_diagnostics) {
        diagnostics();
        next_diagnostics += 60s;
      }
      if (!settled && now - start >= 60s) {
        record([](mf::diagnostics::SoakMemory& m, const mf::launch::ProcessSample& s) { m.settled_kb = s.rss_kb; });
        settled = true;
      }
      drain_events();
      drain_loop_reports();
      if (!stack_.running()) {
        report_.events.push_back({mf::dds::wall_ns(), "the installation stopped: " + stack_.output().substr(stack_.output().size() > 2000 ? stack_.output().size() - 2000 : 0)});
        break;
      }
      std::this_thread::sleep_for(200ms);
    }
    report_.minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / 60;
    const auto host = witness_.snapshot();
    report_.host = {host.placement, host.wakeups, static_cast<double>(host.max_late_ns) * 1e-6, host.max_late_at_ns,
                    host.late_over_5ms, {}};
    for (const auto& stall : host.stalls)
      report_.host.stalls.push_back({stall.at_ns, static_cast<double>(stall.late_ns) * 1e-6});
    if (!settled) record([](mf::diagnostics::SoakMemory& m, const mf::launch::ProcessSample& s) { m.settled_kb = s.rss_kb; });
    // A client's shared-memory segment stays mapped (and faulted in) in each service it spoke to until Fast DDS's
    // segment watchdog sees the client gone: the last round's are let go before the end is measured.
    std::this_thread::sleep_for(5s);
    const int64_t wall_ns = mf::dds::monotonic_ns() - cpu_start_ns_;
    record([&](mf::diagnostics::SoakMemory& m, const mf::launch::ProcessSample& s) {
      m.end_kb = s.rss_kb;
      if (const auto at_start = cpu_at_start_.find(m.instance); at_start != cpu_at_start_.end()) {
        m.cpu_percent = mf::launch::cpu_percent(at_start->second.cpu_ns, s.cpu_ns, wall_ns);
        m.realtime_cpu_percent = mf::launch::cpu_percent(at_start->second.realtime_cpu_ns, s.realtime_cpu_ns, wall_ns);
      }
    });
    collect_loops();
    collect_core_stalls();
    drain_events();
    stack_.stop();
    std::fputs(report_.to_text().c_str(), stdout);
    if (!o_.out.empty()) std::ofstream(o_.out) << report_.to_json().dump(2) << "\n";
    if (report_.failures().empty()) {
      std::remove(stack_.log_file().c_str());
      return 0;
    }
    std::printf("the stack's own log (every service's lines): %s\n", stack_.log_file().c_str());
    return 1;
  }

 private:
  static mf::dds::ParticipantOptions participant_options(const Options& o) {
    mf::dds::ParticipantOptions p;
    p.domain_id = o.domain;
    p.name = "soak/" + std::to_string(getpid());
    // An observer at normal priority, like the spy: were it a shared-memory peer, a service's transport thread
    // pushing into its port would wait on the port's interprocess mutex while the soak's own listener, holding it,
    // sat preempted on the loops' core, and a loop waiting on that transport thread would wait too (traced: camera-gw's
    // datagram thread held 2.3 ms so, a 3.3 ms pose gap).
    p.tool = true;
    mf::dds::use_tool_identity(p, "magfloor-soak");
    return p;
  }

  std::vector<std::string> ctl(std::vector<std::string> words) const {
    std::vector<std::string> argv{o_.bin_dir + "/magfloorctl", "--config", stack_.config_file(), "--domain",
                                  std::to_string(o_.domain)};
    argv.insert(argv.end(), words.begin(), words.end());
    return argv;
  }

  bool wait_levitating(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    mf::msg::ControllerState s;
    while (std::chrono::steady_clock::now() < until && !g_stop) {
      drain_loop_reports();  // the lift's own: a controller counts gaps from its lift on
      if (states_.wait_for_data(200ms))
        while (states_.take(s))
          if (s.levitating()) return true;
    }
    return false;
  }

  // Goals and shapes every engineer tries, within any installation's travel, away from and back to the start.
  void move(int k) {
    static const std::vector<std::vector<std::string>> kMotions = {
        {"goal", "x=20mm"}, {"goal", "x=0mm"},  {"shape", "circle", "r=20mm", "v=50mm/s"},
        {"goal", "y=-15mm"}, {"goal", "y=0mm"}, {"shape", "square", "side=20mm", "v=50mm/s"}};
    const auto& words = kMotions[static_cast<size_t>(k) % kMotions.size()];
    std::vector<std::string> argv = ctl(words);
    const ToolRun r = run_tool(argv, 30s);
    ++report_.motions;
    if (!r.ok()) {
      ++report_.motions_refused;
      report_.events.push_back({mf::dds::wall_ns(), fmt::format("ctl {} {}: {}", words[0], words[1], r.output)});
    }
  }

  // The spy, the recorder and ctl status join the domain and leave it again.
  void diagnostics() {
    ++report_.diagnostics_rounds;
    const std::string dir = "/tmp/mf_soak_rec_" + std::to_string(getpid());
    const std::string domain = std::to_string(o_.domain);
    const ToolRun spy = run_tool({o_.bin_dir + "/magfloor-spy", "--domain", domain, "topics", "verbose"}, 30s);
    const ToolRun rec = run_tool({o_.bin_dir + "/magfloor-recorder", "--domain", domain, "--topics",
                                  "mf/pose,mf/controller/status,mf/coil_feedback", "--out", dir, "--report", "0"},
                                 30s, 10s);
    const ToolRun status = run_tool(ctl({"status"}), 30s);
    fs::remove_all(dir);
    // The recorder exits 1 when its own best-effort readers missed samples (a normal-priority tool on a busy host):
    // reported, not a failure of the stack; any other way it ends is one.
    const bool rec_dropped = WIFEXITED(rec.status) && WEXITSTATUS(rec.status) == 1;
    if (rec_dropped) {
      ++report_.recorder_rounds_with_drops;
      const size_t summary = rec.output.find("stopped;");
      report_.events.push_back({mf::dds::wall_ns(), "recorder (not a failure): " +
                                                        rec.output.substr(summary == std::string::npos ? 0 : summary, 400)});
    }
    for (const auto* t : {&spy, &rec, &status})
      if (!t->ok() && !(t == &rec && rec_dropped)) {
        ++report_.diagnostics_failed;
        report_.events.push_back({mf::dds::wall_ns(), "diagnostics: " + t->output.substr(0, 500)});
      }
  }

  void drain_events() {
    mf::msg::Event e;
    while (events_.take(e)) {
      if (e.kind() == mf::msg::EVENT_SHUTOFF) ++report_.shutoffs;
      else if (e.kind() == mf::msg::EVENT_FAILSAFE) ++report_.failsafes;
      else continue;
      report_.events.push_back({e.stamp().published_ns(), e.source().to_string() + ": " + e.text().to_string()});
    }
  }

  // Samples every service once (memory, CPU) and hands each sample to `set` with its row.
  template <class Set>
  void record(Set set) {
    for (const auto& [name, pid] : pids_) {
      auto it = std::find_if(report_.memory.begin(), report_.memory.end(), [&](const auto& m) { return m.instance == name; });
      if (it == report_.memory.end()) {
        report_.memory.push_back({name});
        it = std::prev(report_.memory.end());
      }
      if (const auto s = mf::launch::sample_process(pid)) set(*it, *s);
      else it->gone = true;
    }
  }

  // Every loop's newest report, and each controller's second with a pose gap over the limit, as they come.
  void drain_loop_reports() {
    mf::msg::LoopReport r;
    while (loops_.take(r)) {
      newest_loops_[{r.instance().to_string(), r.loop().to_string()}] = r;
      if (r.instance().to_string().rfind("controller/", 0) == 0 &&
          r.window_longest_input_gap_ms() > mf::diagnostics::kPoseGapLimitMs)
        report_.pose_gaps.push_back({r.window_longest_input_gap_at_ns(), r.window_longest_input_gap_ms()});
    }
  }

  void collect_core_stalls() {
    std::vector<std::string> placements;
    for (size_t i = 0; i < core_witnesses_.size(); ++i) {
      const auto s = core_witnesses_[i]->snapshot();
      placements.push_back(s.placement);
      for (const auto& stall : s.stalls)
        report_.core_stalls.push_back({realtime_cpus_[i], stall.at_ns, static_cast<double>(stall.late_ns) * 1e-6});
    }
    report_.core_witness = placements.empty() ? "no witness (no real-time core)"
                                              : fmt::format("a witness thread {}", fmt::join(placements, "; "));
  }

  // Every loop's newest report (each service writes one a second).
  void collect_loops() {
    const auto until = std::chrono::steady_clock::now() + 2500ms;
    while (std::chrono::steady_clock::now() < until) {
      loops_.wait_for_data(100ms);
      drain_loop_reports();
    }
    for (const auto& [key, l] : newest_loops_) {
      report_.loops.push_back({key.first, key.second, l.cycles(), l.overruns(), l.lateness_p50_us(), l.lateness_p99_us(),
                               l.lateness_max_us(), l.longest_input_gap_ms(), l.lateness_max_at_ns(),
                               l.longest_input_gap_at_ns()});
      if (key.first.rfind("controller/", 0) == 0)
        report_.longest_pose_gap_ms = std::max(report_.longest_pose_gap_ms, static_cast<double>(l.longest_input_gap_ms()));
    }
  }

  Options o_;
  mf::launch::LocalStack stack_;
  mf::dds::Participant participant_;
  mf::dds::Reader<mf::msg::ControllerStatePubSubType> states_;
  mf::dds::Reader<mf::msg::EventPubSubType> events_;
  mf::dds::Reader<mf::msg::LoopReportPubSubType> loops_;
  std::map<std::pair<std::string, std::string>, mf::msg::LoopReport> newest_loops_;
  std::map<std::string, pid_t> pids_;
  std::map<std::string, mf::launch::ProcessSample> cpu_at_start_;
  int64_t cpu_start_ns_ = 0;
  mf::diagnostics::SoakReport report_;
  mf::realtime::HostStallProbe witness_;  // started with the soak, beside the stack it holds
  // One on each loops' core, above everything of the stack: late only when the host or the kernel held the core,
  // at a cost to the loops of one wake-up a millisecond (a few microseconds).
  std::vector<int> realtime_cpus_;
  std::vector<std::unique_ptr<mf::realtime::HostStallProbe>> core_witnesses_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.bin_dir = own_bin_dir();
  CLI::App app{"magfloor-soak: levitate an installation for N minutes under goals, shapes and diagnostics"};
  app.add_option("--installation", o.installation, "installation name in deploy/config/")->capture_default_str();
  app.add_option("--minutes", o.minutes, "how long to hold")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--domain", o.domain, "DDS domain of the soak's own stack")->capture_default_str();
  app.add_option("--out", o.out, "write the report as JSON here too");
  app.add_option("--bin-dir", o.bin_dir, "where the executables are")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  mf::service::route_fastdds_log_to_spdlog(false);
  std::string file;
  try {
    file = mf::config::find_installation(o.installation, mf::config::default_config_dirs()).string();
  } catch (const mf::config::ConfigError& e) {
    std::fprintf(stderr, "magfloor-soak: %s\n", e.what());
    return 2;
  }
  try {
    // The stack's loops go where its launcher will put them, and the witness knows which cores they are.
    const auto cores = mf::launch::local_realtime_cores(mf::config::load_installation_file(file),
                                                        mf::realtime::affinity_of(0), std::getenv("MAGFLOOR_RT_CPUS"));
    setenv("MAGFLOOR_RT_CPUS", cores.cpus.c_str(), 1);
    Soak soak(o, file, mf::realtime::parse_cpu_list(cores.cpus));
    return soak.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magfloor-soak: %s\n", e.what());
    return 2;
  }
}
