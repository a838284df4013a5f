// The spy survives churn (issue 26): one-shot `spy show` runs while publishers start and are killed around
// them, the spy built under AddressSanitizer (magfloor-spy-asan). A crash there had poisoned a shared-memory port
// for the next client.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

// Debian's Fast DDS 2.9 deletes a StatisticsReaderImpl (64 bytes) through the base's sized delete (56 bytes) when
// a reader goes: ASan's new-delete-type-mismatch, in the library, on every spy's exit. Everything else is checked.
constexpr const char* kAsanOptions = "ASAN_OPTIONS=new_delete_type_mismatch=0";

std::string domain_arg() { return std::to_string(test_domain_id()); }

std::unique_ptr<Process> pose_publisher() {
  return std::make_unique<Process>(
      std::vector<std::string>{test_bin_path("mf-spy-peer"), "pose", domain_arg(), "200", "600"});
}

// Three publishers of mf/pose, one replaced every 250 ms: killed with SIGKILL and SIGTERM in turn, a new one
// started; until stopped.
class Churn {
 public:
  Churn() {
    for (int i = 0; i < 3; ++i) peers_.push_back(pose_publisher());
    thread_ = std::thread([this] {
      for (int k = 0; !stop_; ++k) {
        std::this_thread::sleep_for(250ms);
        peers_.front()->signal(k % 2 ? SIGTERM : SIGKILL);
        peers_.front()->wait(3s);
        peers_.pop_front();
        peers_.push_back(pose_publisher());
        ++replaced_;
      }
    });
  }
  ~Churn() {
    stop_ = true;
    thread_.join();
  }
  int replaced() const { return replaced_; }

 private:
  std::deque<std::unique_ptr<Process>> peers_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int> replaced_{0};
};

// A JSON line of a sample of mf/pose in the spy's output.
bool shows_a_pose(const std::string& out) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{' && nlohmann::json::parse(line, nullptr, false).value("topic", "") == "mf/pose")
      return true;
  return false;
}

struct Outcome {
  int crashed = 0, sanitizer_reports = 0, shown = 0, nothing_shown = 0, other = 0;
  std::string first_bad;
};

void judge(Process& spy, Outcome& o) {
  const int status = spy.wait(30s);
  const std::string out = spy.output();
  const bool report = out.find("AddressSanitizer") != std::string::npos;
  if (report) ++o.sanitizer_reports;
  if (status == -1 || WIFSIGNALED(status)) ++o.crashed;
  else if (WEXITSTATUS(status) == 0 && shows_a_pose(out)) ++o.shown;
  else if (WEXITSTATUS(status) == 1) ++o.nothing_shown;  // "no sample in time": its publisher was just killed
  else ++o.other;
  if ((report || status == -1 || WIFSIGNALED(status) || WEXITSTATUS(status) > 1) && o.first_bad.empty())
    o.first_bad = "status " + std::to_string(status) + ":\n" + out;
}

TEST(SpyChurn, TwoHundredShowsWhilePublishersComeAndGoNeitherCrashNorPoisonThePortsUnderASan) {
  clean_dds_shared_memory();
  Outcome o;
  int replaced = 0;
  {
    Churn churn;
    std::this_thread::sleep_for(1s);
    for (int i = 0; i < 100; ++i) {  // two at a time
      std::vector<std::unique_ptr<Process>> spies;
      for (int j = 0; j < 2; ++j)
        spies.push_back(std::make_unique<Process>(std::vector<std::string>{
            "/usr/bin/env", kAsanOptions, bin_path("magfloor-spy-asan"), "--domain", domain_arg(), "--wait", "1",
            "--json", "show", "mf/pose"}));
      for (auto& s : spies) judge(*s, o);
    }
    replaced = churn.replaced();
  }
  std::printf("200 spy shows beside %d publishers replaced: %d shown, %d nothing in time, %d other, %d crashed, "
              "%d sanitizer reports\n", replaced, o.shown, o.nothing_shown, o.other, o.crashed, o.sanitizer_reports);
  EXPECT_EQ(o.crashed, 0) << o.first_bad;
  EXPECT_EQ(o.sanitizer_reports, 0) << o.first_bad;
  EXPECT_EQ(o.other, 0) << o.first_bad;
  EXPECT_GT(replaced, 100);
  EXPECT_GE(o.shown, 150) << "most find a publisher alive";
  // No port left deaf: the spy as it ships, after all that, hears a new publisher.
  auto fresh = pose_publisher();
  ASSERT_TRUE(fresh->wait_for_output("ready", 10s));
  Process spy({bin_path("magfloor-spy"), "--domain", domain_arg(), "--json", "show", "mf/pose"});
  ASSERT_EQ(spy.wait(20s), 0) << spy.output();
  EXPECT_TRUE(shows_a_pose(spy.output())) << spy.output();
}

}  // namespace
}  // namespace mf::testing
