#pragma once
// What `magfloorctl status` knows about a running system, and how it is shown (text for people, JSON for
// scripts). DDS-free: common/translate/status fills it from samples. Positions are kept in SI and shown in mm
// and degrees.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mf::status {

struct InstallationSummary {
  std::string name;
  std::string description;
  uint32_t domain_id = 0;
  int sections = 0;
  int coils = 0;
  int movers = 0;
};

struct ServiceSummary {
  std::string instance;
  std::string service;
  std::string state;   // configured, active, fault, stopping
  std::string host;
  int pid = 0;
  std::string detail;
};

struct Pose {
  double x_m = 0, y_m = 0, z_m = 0, alpha_rad = 0, beta_rad = 0, gamma_rad = 0;
};

struct MoverSummary {
  int id = 0;
  bool has_pose = false;
  bool pose_valid = false;
  bool pose_stale = false;
  std::string pose_source;   // camera, laser, none
  Pose pose;
  bool has_controller = false;
  std::string controller_state;  // idle, drives-enabled, active, shut-off
  std::string shutoff_reason;    // "" when none
  int shutoff_section = -1;
  double max_abs_current_a = 0;
  int active_coils = 0;
  int saturated_coils = 0;
  bool has_planner = false;
  std::string planner_detail;  // mode, learning run k of n, last error
};

struct SectionSummary {
  int id = 0;
  std::string state;           // idle, active, failsafe, fault, self-test
  int drives = 0;
  int drives_enabled = 0;
  int drives_faulted = 0;
  double max_abs_current_a = 0;
  double supply_voltage_v = 0;
};

struct SystemStatus {
  std::optional<InstallationSummary> installation;
  std::vector<ServiceSummary> services;  // sorted by instance
  std::map<int, MoverSummary> movers;
  std::map<int, SectionSummary> sections;
};

std::string render_text(const SystemStatus& status);
nlohmann::json render_json(const SystemStatus& status);

}  // namespace mf::status
