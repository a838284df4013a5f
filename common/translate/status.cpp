#include "common/translate/status.hpp"

#include <algorithm>
#include <cmath>

#include "common/translate/text.hpp"

namespace mf::translate {

const char* lifecycle_name(mf::msg::Lifecycle state) {
  switch (state) {
    case mf::msg::LIFECYCLE_CONFIGURED: return "configured";
    case mf::msg::LIFECYCLE_ACTIVE: return "active";
    case mf::msg::LIFECYCLE_FAULT: return "fault";
    case mf::msg::LIFECYCLE_STOPPING: return "stopping";
  }
  return "unknown";
}

const char* pose_source_name(uint8_t source) {
  switch (source) {
    case mf::msg::POSE_SOURCE_CAMERA: return "camera";
    case mf::msg::POSE_SOURCE_LASER: return "laser";
    default: return "none";
  }
}

const char* controller_state_name(uint8_t state) {
  switch (state) {
    case mf::msg::CONTROLLER_IDLE: return "idle";
    case mf::msg::CONTROLLER_DRIVES_ENABLED: return "drives-enabled";
    case mf::msg::CONTROLLER_ACTIVE: return "active";
    case mf::msg::CONTROLLER_SHUT_OFF: return "shut-off";
    default: return "unknown";
  }
}

const char* shutoff_reason_name(uint8_t reason) {
  switch (reason) {
    case mf::msg::SHUTOFF_NONE: return "";
    case mf::msg::SHUTOFF_POSE_STALE: return "pose-stale";
    case mf::msg::SHUTOFF_XY_ERROR: return "xy-error";
    case mf::msg::SHUTOFF_YAW_ERROR: return "yaw-error";
    case mf::msg::SHUTOFF_COILS_OUT_OF_RANGE: return "coils-out-of-range";
    case mf::msg::SHUTOFF_RAMP_LAG: return "ramp-lag";
    case mf::msg::SHUTOFF_POSE_INVALID: return "pose-invalid";
    case mf::msg::SHUTOFF_SECTION_FAULT: return "section-fault";
    case mf::msg::SHUTOFF_SECTION_SILENT: return "section-silent";
    case mf::msg::SHUTOFF_SECTION_NOT_DRIVING: return "section-not-driving";
    case mf::msg::SHUTOFF_OPERATOR: return "operator";
    case mf::msg::SHUTOFF_ALLOCATION: return "allocation";
    default: return "unknown";
  }
}

const char* section_state_name(uint8_t state) {
  switch (state) {
    case mf::msg::SECTION_IDLE: return "idle";
    case mf::msg::SECTION_ACTIVE: return "active";
    case mf::msg::SECTION_FAILSAFE: return "failsafe";
    case mf::msg::SECTION_FAULT: return "fault";
    case mf::msg::SECTION_SELF_TEST: return "self-test";
    default: return "unknown";
  }
}

void apply(const mf::msg::InstallationInfo& msg, mf::status::SystemStatus& status) {
  status.installation = mf::status::InstallationSummary{msg.name().to_string(), msg.description().to_string(), msg.domain_id(),
                                                        msg.section_count(), msg.coil_count(),  msg.mover_count()};
}

void apply(const mf::msg::ServiceState& msg, mf::status::SystemStatus& status) {
  mf::status::ServiceSummary s{msg.instance().to_string(), msg.service().to_string(), lifecycle_name(msg.state()),
                               msg.host().to_string(),     msg.pid(),                  msg.detail().to_string()};
  auto& list = status.services;
  auto it = std::find_if(list.begin(), list.end(), [&](const auto& x) { return x.instance == s.instance; });
  if (it != list.end()) *it = s;
  else list.push_back(s);
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.instance < b.instance; });
}

void remove_service(const std::string& instance, mf::status::SystemStatus& status) {
  auto& list = status.services;
  list.erase(std::remove_if(list.begin(), list.end(), [&](const auto& x) { return x.instance == instance; }), list.end());
}

void apply(const mf::msg::MoverPose& msg, mf::status::SystemStatus& status) {
  auto& m = status.movers[msg.mover_id()];
  m.id = msg.mover_id();
  m.has_pose = true;
  const auto& p = msg.pose_in_global();
  const bool finite = std::isfinite(p.x_m()) && std::isfinite(p.y_m()) && std::isfinite(p.z_m()) &&
                      std::isfinite(p.alpha_rad()) && std::isfinite(p.beta_rad()) && std::isfinite(p.gamma_rad());
  m.pose_valid = msg.valid() && finite;
  m.pose_stale = msg.stale();
  m.pose_source = pose_source_name(msg.source());
  m.pose = {p.x_m(), p.y_m(), p.z_m(), p.alpha_rad(), p.beta_rad(), p.gamma_rad()};
}

void apply(const mf::msg::ControllerStatus& msg, mf::status::SystemStatus& status) {
  auto& m = status.movers[msg.mover_id()];
  m.id = msg.mover_id();
  m.has_controller = true;
  m.controller_state = controller_state_name(msg.state());
  m.shutoff_reason = shutoff_reason_name(msg.shutoff_reason());
  m.shutoff_section = msg.shutoff_section();
  m.max_abs_current_a = msg.max_abs_current_a();
  m.active_coils = msg.active_coils();
  m.saturated_coils = msg.saturated_coils();
}

void apply(const mf::msg::CoilFeedback& msg, mf::status::SystemStatus& status) {
  auto& s = status.sections[msg.section_id()];
  s.id = msg.section_id();
  s.state = section_state_name(msg.state());
  s.drives = std::min<int>(msg.drive_count(), static_cast<int>(msg.drive_state().size()));
  s.drives_enabled = 0;
  s.drives_faulted = 0;
  for (int d = 0; d < s.drives; ++d) {
    if (msg.drive_state()[d] == mf::msg::DRIVE_OPERATION_ENABLED) ++s.drives_enabled;
    if (msg.drive_state()[d] == mf::msg::DRIVE_FAULT) ++s.drives_faulted;
  }
  const int coils = std::min<int>(msg.coil_count(), static_cast<int>(msg.measured_current_a().size()));
  double max_abs = 0;
  for (int c = 0; c < coils; ++c) max_abs = std::max(max_abs, std::abs(static_cast<double>(msg.measured_current_a()[c])));
  s.max_abs_current_a = max_abs;
  s.supply_voltage_v = msg.supply_voltage_v();
}

void apply(const mf::msg::PlannerState& msg, mf::status::SystemStatus& status) {
  auto& m = status.movers[msg.mover_id()];
  m.id = msg.mover_id();
  m.has_planner = true;
  m.planner_detail = msg.detail().to_string();
}

mf::msg::InstallationInfo to_installation_info(const mf::config::Installation& inst, uint32_t domain_id, int64_t now_ns) {
  mf::msg::InstallationInfo msg;
  msg.name(bounded(inst.name(), 64));
  msg.description(bounded(inst.description(), 160));
  msg.domain_id(domain_id);
  msg.section_count(static_cast<uint16_t>(inst.stator().sections_size()));
  uint32_t coils = 0;
  for (const auto& s : inst.stator().sections()) coils += s.rows() * s.cols();
  msg.coil_count(static_cast<uint16_t>(coils));
  msg.mover_count(static_cast<uint16_t>(inst.movers_size()));
  for (int k = 0; k < inst.movers_size() && k < 16; ++k) msg.mover_ids()[k] = static_cast<uint16_t>(inst.movers(k).id());
  msg.stamp().measured_ns(now_ns);
  msg.stamp().published_ns(now_ns);
  return msg;
}

}  // namespace mf::translate
