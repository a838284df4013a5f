// magfloor-spy and magfloor-recorder against real publishing processes (tests/dds/spy_peer_main.cpp).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/dds/clock.hpp"
#include "common/diagnostics/csv_log.hpp"
#include "tests/dds/spy_values.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

std::string domain_arg() { return std::to_string(test_domain_id()); }

// match_s: how long the peer waits for a reader before its first sample (mf-spy-peer's MATCH_S).
Process peer(const std::string& mode, double rate_hz, double seconds, double match_s = 1) {
  return Process({test_bin_path("mf-spy-peer"), mode, domain_arg(), std::to_string(rate_hz), std::to_string(seconds),
                  std::to_string(match_s)});
}

std::vector<std::string> spy_args(std::vector<std::string> words) {
  std::vector<std::string> argv{bin_path("magfloor-spy"), "--domain", domain_arg()};
  argv.insert(argv.end(), words.begin(), words.end());
  return argv;
}

// Runs the spy to completion; its output.
std::string run_spy(std::vector<std::string> words, std::chrono::seconds timeout = 30s) {
  Process spy(spy_args(std::move(words)));
  const int status = spy.wait(timeout);
  EXPECT_GE(status, 0) << "the spy did not finish";
  // A crash at exit loses what the spy printed (still in its buffer): say that it crashed.
  EXPECT_FALSE(status >= 0 && WIFSIGNALED(status)) << "the spy died of signal " << WTERMSIG(status);
  return spy.output();
}

json json_of(const std::string& output) {
  const auto start = output.find_first_of("[{");
  if (start == std::string::npos) return json();
  return json::parse(output.substr(start), nullptr, false);
}

std::vector<json> json_lines(const std::string& output) {
  std::vector<json> out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') out.push_back(json::parse(line, nullptr, false));
  return out;
}

const json* topic_named(const json& topics, const std::string& name) {
  for (const auto& t : topics)
    if (t.value("name", "") == name) return &t;
  return nullptr;
}

TEST(Spy, TopicsVerboseMeasuresRatesWithinFivePercent) {
  clean_dds_shared_memory();
  Process pose = peer("pose", 500, 30);
  Process probe = peer("probe", 200, 30);
  ASSERT_TRUE(pose.wait_for_output("ready", 10s));
  ASSERT_TRUE(probe.wait_for_output("ready", 10s));
  const std::string out = run_spy({"topics", "verbose", "--json", "--window", "2", "--wait", "1.5"});
  const json topics = json_of(out);
  ASSERT_TRUE(topics.is_array()) << out;
  const json* p = topic_named(topics, "mf/pose");
  const json* q = topic_named(topics, "mf/probe/status");
  ASSERT_TRUE(p && q) << out;
  EXPECT_NEAR((*p)["rate_hz"].get<double>(), 500.0, 25.0) << out;
  EXPECT_NEAR((*q)["rate_hz"].get<double>(), 200.0, 10.0) << out;
  EXPECT_EQ((*p)["type"], "mf::msg::MoverPose");
  // And for a person: the table has the topic with its rate.
  const std::string table = run_spy({"topics", "verbose", "--window", "1"});
  EXPECT_NE(table.find("mf/probe/status"), std::string::npos) << table;
  EXPECT_NE(table.find("RATE Hz"), std::string::npos) << table;
}

TEST(Spy, ShowPrintsTheExactValuesWritten) {
  clean_dds_shared_memory();
  Process pose = peer("pose", 200, 30);
  ASSERT_TRUE(pose.wait_for_output("ready", 10s));
  const std::string out = run_spy({"show", "mf/pose", "--count", "5", "--json"});
  const auto samples = json_lines(out);
  ASSERT_EQ(samples.size(), 5u) << out;
  for (const json& s : samples) {
    const auto i = s["data"]["frame_number"].get<uint32_t>();
    EXPECT_EQ(s["topic"], "mf/pose");
    EXPECT_EQ(s["data"]["pose_in_global"]["x_m"].get<double>(), pose_x_m(i)) << s.dump();
    EXPECT_EQ(s["data"]["pose_in_global"]["gamma_rad"].get<double>(), pose_gamma_rad(i)) << s.dump();
    EXPECT_EQ(s["data"]["valid"], true);
  }
  // The text form is field by field, nested structs indented.
  const std::string text = run_spy({"show", "mf/pose"});
  EXPECT_NE(text.find("pose_in_global:\n  x_m: "), std::string::npos) << text;
  EXPECT_NE(text.find("frame_number: "), std::string::npos) << text;
}

TEST(Spy, PrintsAWriterOfATypeItWasNotBuiltWith) {
  clean_dds_shared_memory();
  // The spy starts first and waits; the writer comes later with a type the spy binary does not have.
  Process spy(spy_args({"show", "mf/probe/status", "--count", "2", "--json", "--wait", "15"}));
  std::this_thread::sleep_for(1500ms);
  Process probe = peer("probe", 100, 30);
  ASSERT_GE(spy.wait(30s), 0);
  const auto samples = json_lines(spy.output());
  ASSERT_EQ(samples.size(), 2u) << spy.output();
  for (const json& s : samples) {
    EXPECT_EQ(s["type"], "mf::probe::FutureStatus");
    EXPECT_EQ(s["type_source"], "discovered");
    const json& d = s["data"];
    const auto i = static_cast<uint32_t>(d["measured_ns"].get<int64_t>() / 1000);
    EXPECT_EQ(d["added_field_m"].get<double>(), probe_added_m(i)) << s.dump();
    EXPECT_EQ(d["gain_z"]["axis"], "z");
    EXPECT_EQ(d["gain_z"]["kp"].get<double>(), 1.0 / 7.0);
    EXPECT_EQ(d["samples"][1].get<float>(), static_cast<float>(i));
    EXPECT_EQ(d["ok"], i % 2 == 0);
  }
}

TEST(Spy, ContentFilterSelectsSamplesAndABadOneIsAClearError) {
  clean_dds_shared_memory();
  Process pose = peer("pose", 500, 30);
  ASSERT_TRUE(pose.wait_for_output("ready", 10s));
  const auto samples = json_lines(run_spy({"show", "mf/pose", "--count", "3", "--json", "--where", "frame_number > 1500"}));
  ASSERT_EQ(samples.size(), 3u);
  for (const json& s : samples) EXPECT_GT(s["data"]["frame_number"].get<uint32_t>(), 1500u);
  Process bad(spy_args({"show", "mf/pose", "--where", "frame_number >"}));
  EXPECT_EQ(bad.wait(20s), 2 << 8);
  EXPECT_NE(bad.output().find("expected a value after '>'"), std::string::npos) << bad.output();
  Process unknown(spy_args({"show", "mf/pose", "--where", "framenumber > 3"}));
  EXPECT_EQ(unknown.wait(20s), 2 << 8);
  EXPECT_NE(unknown.output().find("has no field 'framenumber'"), std::string::npos) << unknown.output();
}

TEST(Spy, HealthFlagsAStoppedWriterWithinThreeDeadlines) {
  clean_dds_shared_memory();
  Process pose = peer("pose", 1000, 60);
  ASSERT_TRUE(pose.wait_for_output("ready", 10s));
  Process spy(spy_args({"health", "--watch", "--topics", "mf/pose", "--duration", "40"}));
  ASSERT_TRUE(spy.wait_for_output("mf/pose OK", 15s) || spy.wait_for_output("-> OK", 15s)) << spy.output();
  // The one-shot table says the same as the watch.
  const std::string table = run_spy({"health", "--topics", "mf/pose"});
  EXPECT_NE(table.find("mf/pose                   OK"), std::string::npos) << table;
  const double killed_s = static_cast<double>(dds::wall_ns()) * 1e-9;
  pose.signal(SIGKILL);
  // A busy host can stall the writer for a deadline before the kill (CI: "OK -> TIMED OUT" 3.3 s before it,
  // "-> OK" 2 ms later); the flag that counts is the last one, which nothing follows back to OK.
  // "<wall time> mf/pose OK -> TIMED OUT: last sample 21 ms ago (timeout 20 ms)"
  double flagged_s = 0.0;
  const auto give_up = std::chrono::steady_clock::now() + 5s;
  for (;;) {
    const std::string out = spy.output();
    const auto flag = out.rfind("OK -> TIMED OUT");
    if (flag != std::string::npos && out.find("-> OK", flag) == std::string::npos) {
      const auto at = out.rfind('\n', flag);
      flagged_s = std::stod(out.substr(at == std::string::npos ? 0 : at + 1));
      break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), give_up) << "no lasting TIMED OUT after the kill:\n" << out;
    std::this_thread::sleep_for(20ms);
  }
  const std::string out = spy.output();
  const double deadline_s = 0.010;  // mf/pose's deadline_s in deploy/topics.textproto
  std::printf("flagged %.1f ms after the writer was killed (limit %.0f ms)\n", (flagged_s - killed_s) * 1e3,
              3e3 * deadline_s);
  EXPECT_LT(flagged_s - killed_s, 3 * deadline_s) << out;
  EXPECT_GT(flagged_s - killed_s, 0.0) << out;
}

// LOST is two numbers: what the spy's own reader missed, and what the installation's readers reported on mf/events
// (summed over them). A starved spy is no fault of the stack's, a reader's loss is: neither is taken for the other.
TEST(Spy, HealthCountsItsOwnLossesApartFromWhatTheReadersReported) {
  clean_dds_shared_memory();
  // 200 Hz: the spy's own reader (over UDP, a receive buffer of seconds at this rate) loses nothing even when late.
  Process lossy = peer("lossy", 200, 30);
  ASSERT_TRUE(lossy.wait_for_output("ready", 10s));
  // The table's JSON array, whatever a busy host's Fast DDS may have logged before it ("[RTPS_... Warning]").
  Process spy(spy_args({"health", "--json", "--topics", "mf/pose"}));
  const int status = spy.wait(30s);
  const std::string out = spy.output();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status << ": " << out;
  const auto start = out.find("[\n");
  ASSERT_NE(start, std::string::npos) << out;
  const json rows = json::parse(out.substr(start), nullptr, false);
  ASSERT_TRUE(rows.is_array()) << out;
  const json* pose = nullptr;
  for (const auto& r : rows)
    if (r.value("topic", "") == "mf/pose") pose = &r;
  ASSERT_NE(pose, nullptr) << rows.dump(2);
  EXPECT_EQ((*pose)["lost_by_readers"].get<uint64_t>(), 17u + 5u) << pose->dump(2);
  EXPECT_EQ((*pose)["lost_by_spy"].get<uint64_t>(), 0u) << pose->dump(2);
  EXPECT_GT((*pose)["rate_hz"].get<double>(), 150.0) << pose->dump(2);
  const std::string table = run_spy({"health", "--topics", "mf/pose"});
  EXPECT_NE(table.find(" 0/22 "), std::string::npos) << table;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file, std::vector<std::string>& header) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  if (std::getline(in, line)) header = diagnostics::split_csv_line(line);
  while (std::getline(in, line)) rows.push_back(diagnostics::split_csv_line(line));
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<size_t>(it - header.begin());
}

TEST(Recorder, RecordsOneKilohertzForThirtySecondsWithoutDrops) {
  clean_dds_shared_memory();
  const auto dir = std::filesystem::temp_directory_path() / ("mf_recorder_" + domain_arg());
  std::filesystem::remove_all(dir);
  Process recorder({bin_path("magfloor-recorder"), "--domain", domain_arg(), "--topics", "mf/pose", "--out", dir.string()});
  ASSERT_TRUE(recorder.wait_for_output("recording", 10s));
  Process pose = peer("pose", 1000, 30, 20);
  ASSERT_TRUE(pose.wait_for_output("ready", 30s));
  ASSERT_NE(pose.output().find("a reader matched"), std::string::npos)
      << "the recorder's reader did not match the writer within 20 s: " << pose.output();
  ASSERT_EQ(pose.wait(60s), 0);
  ASSERT_NE(pose.output().find("published 30000"), std::string::npos) << pose.output();
  std::this_thread::sleep_for(1s);
  recorder.signal(SIGTERM);
  EXPECT_EQ(recorder.wait(10s), 0) << recorder.output();
  EXPECT_NE(recorder.output().find("mf/pose: 30000 samples written, 0 dropped"), std::string::npos) << recorder.output();

  std::vector<std::string> header;
  const auto rows = read_csv(dir / "mf_pose.csv", header);
  ASSERT_EQ(rows.size(), 30000u);
  const size_t frame = column(header, "frame_number"), x = column(header, "pose_in_global.x_m"),
               gamma = column(header, "pose_in_global.gamma_rad"), seq = column(header, "sequence");
  column(header, "source_timestamp_ns");
  column(header, "reception_timestamp_ns");
  for (size_t r = 0; r < rows.size(); ++r) {
    const auto i = static_cast<uint32_t>(std::stoul(rows[r][frame]));
    ASSERT_EQ(i, r + 1);
    ASSERT_EQ(std::stod(rows[r][x]), pose_x_m(i)) << "row " << r;
    ASSERT_EQ(std::stod(rows[r][gamma]), pose_gamma_rad(i)) << "row " << r;
    ASSERT_EQ(std::stoull(rows[r][seq]), r + 1);
  }
}

TEST(Recorder, OnRunWritesOneFileSetPerRun) {
  clean_dds_shared_memory();
  const auto dir = std::filesystem::temp_directory_path() / ("mf_recorder_runs_" + domain_arg());
  std::filesystem::remove_all(dir);
  Process recorder({bin_path("magfloor-recorder"), "--domain", domain_arg(), "--topics", "mf/pose", "--out",
                    dir.string(), "--on-run"});
  ASSERT_TRUE(recorder.wait_for_output("recording", 10s));
  std::this_thread::sleep_for(1s);
  Process runs({test_bin_path("mf-spy-peer"), "runs", domain_arg()});
  ASSERT_EQ(runs.wait(30s), 0);
  recorder.signal(SIGTERM);
  EXPECT_EQ(recorder.wait(10s), 0) << recorder.output();
  EXPECT_NE(recorder.output().find("2 run(s)"), std::string::npos) << recorder.output();
  std::vector<std::string> entries;
  for (const auto& e : std::filesystem::directory_iterator(dir)) entries.push_back(e.path().filename().string());
  std::sort(entries.begin(), entries.end());
  ASSERT_EQ(entries, (std::vector<std::string>{"run-1", "run-2"}));
  for (const char* run : {"run-1", "run-2"}) {
    std::vector<std::string> header;
    const auto rows = read_csv(dir / run / "mf_pose.csv", header);
    EXPECT_NEAR(static_cast<double>(rows.size()), 2000.0, 100.0) << run;  // 2 s at 1 kHz
  }
}

}  // namespace
}  // namespace mf::testing
