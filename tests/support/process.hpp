#pragma once
// A child process for multi-process tests: spawned with arguments, stdout captured to a file, stopped and reaped
// on destruction (SIGTERM, then SIGKILL) so that no test leaves a process behind.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace mf::testing {

class Process {
 public:
  explicit Process(std::vector<std::string> argv);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void signal(int sig);
  // Waits for exit; returns the exit status (as from waitpid), or -1 on timeout.
  int wait(std::chrono::milliseconds timeout);
  // Everything the process printed on stdout and stderr so far.
  std::string output() const;
  // The lines of output() a failure is read by: warnings, errors, fatal signals and start-up steps, the same line
  // repeated once, at most `max_lines` (the newest). A stack's log is mostly info lines that hide them.
  std::string notable_output(size_t max_lines = 60) const;
  // Waits until the output contains `text`; false on timeout.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds timeout) const;
  // Waits until the output contains one of `texts`: the index of the first of them it contains (in their order),
  // or -1 on timeout.
  int wait_for_any_output(const std::vector<std::string>& texts, std::chrono::milliseconds timeout) const;

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::string log_path_;
};

// What a process run to its end said: its exit code (-1: ended by a signal, or still running at the timeout) and
// everything it printed. `timed_out`: it was still running, and was stopped.
struct Finished {
  int exit_code = -1;
  std::string output;
  bool timed_out = false;
};
Finished run_to_exit(std::vector<std::string> argv, std::chrono::milliseconds timeout);

// A DDS domain id for this test process, so that tests running side by side do not see each other.
unsigned test_domain_id();

// Removes shared-memory segments left by killed Fast DDS processes.
void clean_dds_shared_memory();

std::string bin_path(const std::string& name);       // build/bin/<name>
std::string test_bin_path(const std::string& name);  // build/tests/<name>

}  // namespace mf::testing
