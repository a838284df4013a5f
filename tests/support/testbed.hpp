#pragma once
// A multi-host test bed on this machine: one network namespace per "host", each with an eth0 on a bridge that
// lives in a namespace of its own (the switch). The hosts' addresses exist only on that bridge; there is no route
// out, so no traffic leaves the test bed. Made and torn down by the test (as root); the destructor kills what runs
// in the namespaces and deletes them, and a new test bed first sweeps away any a crashed test left behind.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace mf::testing {

class TestBedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TestBed {
 public:
  // Throws TestBedError naming the command that failed (not root, no iproute2, ...).
  explicit TestBed(const std::vector<std::string>& hosts);
  ~TestBed();
  TestBed(const TestBed&) = delete;
  TestBed& operator=(const TestBed&) = delete;

  const std::string& address(const std::string& host) const;   // e.g. "10.77.0.3"
  const std::string& netns(const std::string& host) const;     // the namespace's name
  // argv run on `host`, with `env` ("NAME=value") set: ip netns exec NS env ... argv (both exec, so the pid is
  // the program's own and signals reach it).
  std::vector<std::string> on(const std::string& host, const std::vector<std::string>& argv,
                              const std::vector<std::string>& env = {}) const;
  // The pids of the processes that run on `host`.
  std::vector<int> pids(const std::string& host) const;
  // Cuts the host's cable at the switch (its port goes down) and plugs it back.
  void cut(const std::string& host);
  void restore(const std::string& host);

 private:
  struct Host {
    std::string netns, address, switch_port;
  };
  const Host& host(const std::string& name) const;

  std::string prefix_;
  std::string switch_ns_;
  std::map<std::string, Host> hosts_;
};

// Runs a command to completion (10 s at most); its output. Throws TestBedError with the output if it fails.
std::string run_checked(const std::vector<std::string>& argv);

}  // namespace mf::testing
