#include "tests/support/testbed.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

constexpr const char* kIp = "/usr/sbin/ip";
constexpr const char* kNamePrefix = "mftb";  // mftb<pid>-<host>

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

void delete_netns(const std::string& ns) {
  // Whatever still runs there keeps the namespace alive: kill it first.
  Process pids({kIp, "netns", "pids", ns});
  pids.wait(std::chrono::seconds(5));
  for (const std::string& pid : words(pids.output())) ::kill(std::stoi(pid), SIGKILL);
  Process del({kIp, "netns", "del", ns});
  del.wait(std::chrono::seconds(5));
}

// Namespaces of test beds whose test process is gone.
void sweep_stale() {
  Process list({kIp, "netns", "list"});
  list.wait(std::chrono::seconds(5));
  std::istringstream in(list.output());
  for (std::string line; std::getline(in, line);) {
    const std::string ns = line.substr(0, line.find(' '));
    if (ns.rfind(kNamePrefix, 0) != 0) continue;
    const auto dash = ns.find('-');
    const size_t digits = std::strlen(kNamePrefix);
    const int pid = std::atoi(ns.substr(digits, dash - digits).c_str());
    if (pid > 0 && pid != getpid() && ::kill(pid, 0) != 0) delete_netns(ns);
  }
}

// The host's reserved ports (./magfloor setup reserves the sensor ports there): a namespace starts with none, and a
// DDS participant's outgoing socket could be given 51001 before the camera gateway binds it.
std::string host_reserved_ports() {
  std::ifstream in("/proc/sys/net/ipv4/ip_local_reserved_ports");
  std::string ports;
  std::getline(in, ports);
  return ports;
}

}  // namespace

std::string run_checked(const std::vector<std::string>& argv) {
  Process p(argv);
  const int status = p.wait(std::chrono::seconds(10));
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string command;
    for (const auto& a : argv) command += a + " ";
    throw TestBedError("test bed: '" + command + "' failed: " + p.output());
  }
  return p.output();
}

TestBed::TestBed(const std::vector<std::string>& hosts) {
  if (geteuid() != 0) throw TestBedError("the multi-host test bed needs root (network namespaces)");
  sweep_stale();
  prefix_ = std::string(kNamePrefix) + std::to_string(getpid()) + "-";
  switch_ns_ = prefix_ + "switch";
  try {
    run_checked({kIp, "netns", "add", switch_ns_});
    run_checked({kIp, "-n", switch_ns_, "link", "add", "br0", "type", "bridge", "mcast_snooping", "0"});
    run_checked({kIp, "-n", switch_ns_, "link", "set", "br0", "up"});
    const std::string reserved = host_reserved_ports();
    int index = 1;
    for (const std::string& name : hosts) {
      Host h{prefix_ + name, "10.77.0." + std::to_string(index), "port" + std::to_string(index)};
      ++index;
      run_checked({kIp, "netns", "add", h.netns});
      if (!reserved.empty())
        run_checked({kIp, "netns", "exec", h.netns, "/usr/sbin/sysctl", "-q", "-w", "net.ipv4.ip_local_reserved_ports=" + reserved});
      run_checked({kIp, "-n", h.netns, "link", "set", "lo", "up"});
      run_checked({kIp, "link", "add", "eth0", "netns", h.netns, "type", "veth", "peer", "name", h.switch_port,
                   "netns", switch_ns_});
      run_checked({kIp, "-n", switch_ns_, "link", "set", h.switch_port, "master", "br0", "up"});
      run_checked({kIp, "-n", h.netns, "addr", "add", h.address + "/24", "dev", "eth0"});
      run_checked({kIp, "-n", h.netns, "link", "set", "eth0", "up"});
      // Multicast (DDS's simple discovery) goes out on the bridge too; still no default route.
      run_checked({kIp, "-n", h.netns, "route", "add", "224.0.0.0/4", "dev", "eth0"});
      hosts_[name] = h;
    }
  } catch (...) {
    for (const auto& [name, h] : hosts_) delete_netns(h.netns);
    delete_netns(switch_ns_);
    throw;
  }
}

TestBed::~TestBed() {
  for (const auto& [name, h] : hosts_) delete_netns(h.netns);
  delete_netns(switch_ns_);
}

const TestBed::Host& TestBed::host(const std::string& name) const {
  auto it = hosts_.find(name);
  if (it == hosts_.end()) throw TestBedError("test bed: no host " + name);
  return it->second;
}

const std::string& TestBed::address(const std::string& name) const { return host(name).address; }
const std::string& TestBed::netns(const std::string& name) const { return host(name).netns; }

std::vector<std::string> TestBed::on(const std::string& name, const std::vector<std::string>& argv,
                                     const std::vector<std::string>& env) const {
  std::vector<std::string> out{kIp, "netns", "exec", host(name).netns, "/usr/bin/env"};
  out.insert(out.end(), env.begin(), env.end());
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

std::vector<int> TestBed::pids(const std::string& name) const {
  std::vector<int> out;
  for (const std::string& pid : words(run_checked({kIp, "netns", "pids", host(name).netns}))) out.push_back(std::stoi(pid));
  return out;
}

void TestBed::cut(const std::string& name) {
  run_checked({kIp, "-n", switch_ns_, "link", "set", host(name).switch_port, "down"});
}

void TestBed::restore(const std::string& name) {
  run_checked({kIp, "-n", switch_ns_, "link", "set", host(name).switch_port, "up"});
}

}  // namespace mf::testing
