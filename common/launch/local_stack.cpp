#include "common/launch/local_stack.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <google/protobuf/text_format.h>

#include "common/config/loader.hpp"
#include "common/launch/spawn.hpp"

namespace mf::launch {

LocalStack::LocalStack(const LocalStackOptions& o) : log_file_(o.log_file) {
  auto inst = mf::config::load_installation_file(o.installation_file);
  if (o.sensor_port != 0) {
    if (inst.sensors().has_camera()) inst.mutable_sensors()->mutable_camera()->set_port(o.sensor_port);
    if (inst.sensors().has_laser()) inst.mutable_sensors()->mutable_laser()->set_port(o.sensor_port + 1u);
  }
  config_file_ = "/tmp/mf_stack_" + std::to_string(getpid()) + "_" + std::to_string(o.domain_id) + ".textproto";
  std::string text;
  google::protobuf::TextFormat::PrintToString(inst, &text);
  std::ofstream(config_file_) << "# " << inst.name() << " for a stack of its own (from " << o.installation_file
                              << ")\n" << text;
  std::vector<std::string> argv{o.launcher, "--config", config_file_, "--domain", std::to_string(o.domain_id)};
  argv.insert(argv.end(), o.extra_args.begin(), o.extra_args.end());
  pid_ = spawn_process(argv, {log_file_, false});
}

LocalStack::~LocalStack() {
  if (!reaped_ && pid_ > 0) stop(std::chrono::seconds(20));
  std::remove(config_file_.c_str());
}

std::string LocalStack::output() const {
  std::ifstream in(log_file_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, pid_t> LocalStack::services(std::chrono::milliseconds timeout) {
  // The launcher's listing: "  amplifier/0      pid 1234", ended by its "look:" line.
  static const std::regex line(R"(^  (\S+)\s+pid (\d+)$)");
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    const std::string out = output();
    if (out.find("\nlook:") != std::string::npos) {
      std::map<std::string, pid_t> found;
      std::istringstream in(out);
      std::string l;
      std::smatch m;
      while (std::getline(in, l))
        if (std::regex_match(l, m, line)) found[m[1]] = static_cast<pid_t>(std::stol(m[2]));
      return found;
    }
    if (!running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return {};
}

bool LocalStack::running() {
  if (reaped_) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

int LocalStack::stop(std::chrono::milliseconds grace) {
  if (reaped_) return status_;
  status_ = stop_process(pid_, grace);
  reaped_ = true;
  return status_;
}

}  // namespace mf::launch
