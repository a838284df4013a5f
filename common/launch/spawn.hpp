#pragma once
// Starting and reaping child processes (the launcher's services, the tests' peers).
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace mf::launch {

struct SpawnOptions {
  std::string output_file;        // stdout and stderr go here; empty: inherited
  bool own_process_group = false; // a terminal's Ctrl-C then reaches only the parent, which stops children in order
};

// argv[0] is the executable path. Throws std::runtime_error naming it if it cannot be started.
pid_t spawn_process(const std::vector<std::string>& argv, const SpawnOptions& options);

// Waits up to `timeout` for the child to exit; its waitpid status, or nullopt if it is still running.
std::optional<int> wait_for_exit(pid_t pid, std::chrono::milliseconds timeout);

// SIGTERM, then SIGKILL after `grace`; returns the waitpid status.
int stop_process(pid_t pid, std::chrono::milliseconds grace);

// "exited with code 3", "killed by signal 9 (Killed)".
std::string describe_exit(int status);

}  // namespace mf::launch
