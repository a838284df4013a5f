#include "tests/support/process.hpp"

#include "common/launch/spawn.hpp"
#include "common/launch/stale_shm.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mf::testing {

Process::Process(std::vector<std::string> argv) {
  static int counter = 0;
  log_path_ = "/tmp/mf_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".log";
  pid_ = mf::launch::spawn_process(argv, {log_path_, false});
}

Process::~Process() {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGTERM);
    if (wait(std::chrono::milliseconds(3000)) == -1) {
      ::kill(pid_, SIGKILL);
      wait(std::chrono::milliseconds(3000));
    }
  }
  std::remove(log_path_.c_str());
}

bool Process::running() {
  if (reaped_) return false;
  const pid_t r = waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

void Process::signal(int sig) {
  if (!reaped_) ::kill(pid_, sig);
}

int Process::wait(std::chrono::milliseconds timeout) {
  if (reaped_) return status_;
  const auto status = mf::launch::wait_for_exit(pid_, timeout);
  if (!status) return -1;
  reaped_ = true;
  status_ = *status;
  return status_;
}

std::string Process::output() const {
  std::ifstream in(log_path_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Process::notable_output(size_t max_lines) const {
  static const std::regex notable(R"((warning|error|critical|fatal|killed|start-up|lost participant|FAILED))");
  std::vector<std::string> kept;
  std::set<std::string> seen;
  std::stringstream all(output());
  for (std::string line; std::getline(all, line);) {
    if (!std::regex_search(line, notable)) continue;
    // The same complaint at another time is the same line: compare without the leading time stamp.
    const auto body = line.find(' ') == std::string::npos ? line : line.substr(line.find(' ') + 1);
    if (seen.insert(body).second) kept.push_back(line);
  }
  const size_t from = kept.size() > max_lines ? kept.size() - max_lines : 0;
  std::string out;
  if (from > 0) out = "(" + std::to_string(from) + " earlier notable lines left out)\n";
  for (size_t k = from; k < kept.size(); ++k) out += kept[k] + "\n";
  return out;
}

bool Process::wait_for_output(const std::string& text, std::chrono::milliseconds timeout) const {
  return wait_for_any_output({text}, timeout) == 0;
}

int Process::wait_for_any_output(const std::vector<std::string>& texts, std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const std::string out = output();
    for (size_t i = 0; i < texts.size(); ++i)
      if (out.find(texts[i]) != std::string::npos) return static_cast<int>(i);
    if (std::chrono::steady_clock::now() > until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

unsigned test_domain_id() {
  if (const char* env = std::getenv("MAGFLOOR_TEST_DOMAIN"); env && *env) return static_cast<unsigned>(std::atoi(env));
  return 100 + static_cast<unsigned>(getpid()) % 100;
}

void clean_dds_shared_memory() { mf::launch::clean_stale_shared_memory(); }

std::string bin_path(const std::string& name) { return std::string(MAGFLOOR_BIN_DIR) + "/" + name; }
std::string test_bin_path(const std::string& name) { return std::string(MAGFLOOR_TEST_BIN_DIR) + "/" + name; }

Finished run_to_exit(std::vector<std::string> argv, std::chrono::milliseconds timeout) {
  Process p(std::move(argv));
  const int status = p.wait(timeout);
  return {status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1, p.output(), status == -1};
}

}  // namespace mf::testing
