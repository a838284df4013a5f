#pragma once
// Which processes make up an installation on this machine, in start order: the supervisor, the plant simulator,
// one amplifier per stator section, the sensor gateways the installation has, pose fusion, and a controller and a
// planner per mover. Stopping goes in the reverse order (controllers before amplifiers: the sections fail safe).
#include <cstdint>
#include <string>
#include <vector>

#include "common/config/magfloor_config.pb.h"

namespace mf::launch {

struct ProcessSpec {
  std::string instance;               // e.g. "amplifier/3"
  std::string executable;             // file name in the bin directory
  std::vector<std::string> args;      // without argv[0]
};

struct LaunchOptions {
  std::string config_file;            // passed to every service as --config
  uint32_t domain_id = 0;
  std::string log_level = "info";
  std::string security_dir;           // passed to every service as --security-dir when not empty (DDS Security)
};

std::vector<ProcessSpec> launch_plan(const mf::config::Installation& installation, const LaunchOptions& options);

}  // namespace mf::launch
