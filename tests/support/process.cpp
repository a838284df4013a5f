#include "tests/support/process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace mf::testing {

Process::Process(std::vector<std::string> argv) {
  static int counter = 0;
  log_path_ = "/tmp/mf_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const int rc = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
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
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() > until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

std::string Process::output() const {
  std::ifstream in(log_path_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Process::wait_for_output(const std::string& text, std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (output().find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

unsigned test_domain_id() {
  if (const char* env = std::getenv("MAGFLOOR_TEST_DOMAIN"); env && *env) return static_cast<unsigned>(std::atoi(env));
  return 100 + static_cast<unsigned>(getpid()) % 100;
}

void clean_dds_shared_memory() {
  // fastdds-tools' own cleaner removes only segments whose owners are gone.
  const int rc = std::system("fastdds shm clean >/dev/null 2>&1");
  (void)rc;
}

std::string bin_path(const std::string& name) { return std::string(MAGFLOOR_BIN_DIR) + "/" + name; }
std::string test_bin_path(const std::string& name) { return std::string(MAGFLOOR_TEST_BIN_DIR) + "/" + name; }

}  // namespace mf::testing
