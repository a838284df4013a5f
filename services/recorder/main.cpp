// magfloor-recorder (./magfloor record): chosen topics to CSV, one file per topic, for MATLAB or PlotJuggler.
//   magfloor-recorder --topics 'mf/pose,mf/controller/*' --out recordings/today
//   magfloor-recorder --on-run --out recordings     one directory per planner run with "log this run" set
// Prints what it wrote and dropped every --report seconds and at the end (SIGINT/SIGTERM). Exit codes: 0 stopped,
// 1 samples were dropped, 2 bad command line or set-up.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common/introspection/recorder.hpp"
#include "common/service/dds_options.hpp"
#include "common/service/fastdds_log.hpp"

namespace {
volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  mf::introspection::RecorderOptions options;
  std::string topics = "mf/*";
  std::string out = "recordings";
  double max_file_mb = 256;
  double report_s = 10;
  CLI::App app{"magfloor-recorder: record DDS topics to CSV, one file per topic, one column per field"};
  app.add_option("--topics", topics, "comma-separated topic globs")->capture_default_str();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_flag("--on-run", options.on_run, "record only while the planner's log_run is set, one directory per run");
  app.add_option("--max-file-mb", max_file_mb, "rotate a topic's file past this size")->capture_default_str();
  app.add_option("--format", options.format, "file format (csv)")->capture_default_str();
  mf::service::add_dds_options(app, options.observer.participant, "recorder");
  app.add_option("--report", report_s, "seconds between progress lines (0: only at the end)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  mf::service::route_fastdds_log_to_spdlog(false);

  options.topics = mf::diagnostics::TopicPattern(topics);
  options.out_dir = out;
  options.max_file_bytes = static_cast<uint64_t>(max_file_mb * 1024 * 1024);
  options.observer.participant.name = "recorder/" + std::to_string(getpid());
  options.observer.participant.tool = true;  // shares no memory with the services (participant.hpp)
  try {
    mf::introspection::Recorder recorder(options);
    std::printf("recording %s to %s%s\n", topics.c_str(), out.c_str(), options.on_run ? " (per run)" : "");
    std::fflush(stdout);
    auto last_report = std::chrono::steady_clock::now();
    while (!g_stop) {
      recorder.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (report_s > 0 && std::chrono::steady_clock::now() - last_report > std::chrono::duration<double>(report_s)) {
        std::fputs(recorder.summary().c_str(), stdout);
        std::fflush(stdout);
        last_report = std::chrono::steady_clock::now();
      }
    }
    recorder.close();
    const auto totals = recorder.totals();
    uint64_t dropped = 0;
    for (const auto& [topic, t] : totals) dropped += t.dropped;
    std::printf("stopped; %d run(s)\n%s", recorder.runs_started(), recorder.summary().c_str());
    std::fflush(stdout);
    return dropped > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magfloor-recorder: %s\n", e.what());
    return 2;
  }
}
