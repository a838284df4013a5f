#pragma once
// An installation run on this host by magfloor-launch as a child process, for the tools and tests that drive and
// measure it (magfloor-soak, the CPU budget benchmark, system tests): on a DDS domain and sensor ports of its own
// (a private copy of the installation file, so that it shares nothing with a stack beside it), its services' pids
// read from the launcher's own listing, stopped as Ctrl-C stops it. DDS-free: whoever needs to know that the mover
// levitates asks DDS itself.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace mf::launch {

struct LocalStackOptions {
  std::string launcher;            // path of magfloor-launch
  std::string installation_file;   // the installation as shipped
  uint32_t domain_id = 0;
  uint16_t sensor_port = 0;        // the camera's (and the laser's + 1) UDP port: 0 keeps the installation's
  std::string log_file;            // the launcher's and the services' output
  std::vector<std::string> extra_args;
};

class LocalStack {
 public:
  // Throws std::runtime_error naming what failed (the installation file, the launcher).
  explicit LocalStack(const LocalStackOptions& options);
  ~LocalStack();
  LocalStack(const LocalStack&) = delete;
  LocalStack& operator=(const LocalStack&) = delete;

  // Service instance -> pid, once the launcher has listed them (empty if it did not within the timeout).
  std::map<std::string, pid_t> services(std::chrono::milliseconds timeout = std::chrono::seconds(30));
  pid_t pid() const { return pid_; }
  bool running();
  // SIGTERM, then SIGKILL after `grace`: the launcher stops its services in order. Its waitpid status.
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(20));
  std::string output() const;
  const std::string& config_file() const { return config_file_; }
  const std::string& log_file() const { return log_file_; }

 private:
  std::string config_file_;
  std::string log_file_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

}  // namespace mf::launch
