#include "common/status/system_status.hpp"

#include <cmath>

#include <fmt/format.h>

namespace mf::status {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::string pose_text(const Pose& p) {
  return fmt::format("x {:8.3f} y {:8.3f} z {:6.3f} mm  a {:7.3f} b {:7.3f} g {:8.3f} deg", p.x_m * 1e3, p.y_m * 1e3,
                     p.z_m * 1e3, p.alpha_rad * kRadToDeg, p.beta_rad * kRadToDeg, p.gamma_rad * kRadToDeg);
}

}  // namespace

std::string render_text(const SystemStatus& s) {
  std::string out;
  if (s.installation) {
    const auto& i = *s.installation;
    out += fmt::format("installation {}: {} section{}, {} coils, {} mover{} configured, DDS domain {}\n", i.name,
                       i.sections, i.sections == 1 ? "" : "s", i.coils, i.movers, i.movers == 1 ? "" : "s",
                       i.domain_id);
  }
  out += fmt::format("services ({}):\n", s.services.size());
  for (const auto& svc : s.services)
    out += fmt::format("  {:<16} {:<10} pid {:<7} host {}{}\n", svc.instance, svc.state, svc.pid, svc.host,
                       svc.detail.empty() ? "" : "  " + svc.detail);
  if (s.movers.empty()) {
    out += "movers: none reporting\n";
  } else {
    for (const auto& [id, m] : s.movers) {
      out += fmt::format("mover {}: ", id);
      if (!m.has_pose) out += "no pose";
      else if (!m.pose_valid) out += fmt::format("pose invalid ({})", m.pose_source);
      else out += pose_text(m.pose) + fmt::format(" ({}{})", m.pose_source, m.pose_stale ? ", stale" : "");
      if (m.has_controller) {
        out += fmt::format("  controller {}", m.controller_state);
        if (!m.shutoff_reason.empty()) {
          out += fmt::format(" ({}", m.shutoff_reason);
          if (m.shutoff_section >= 0) out += fmt::format(", section {}", m.shutoff_section);
          out += ")";
        }
        out += fmt::format("  max {:.2f} A, {} active, {} saturated", m.max_abs_current_a, m.active_coils,
                           m.saturated_coils);
      } else {
        out += "  no controller";
      }
      if (m.has_planner) out += fmt::format("  planner {}", m.planner_detail);
      out += "\n";
    }
  }
  if (s.sections.empty()) {
    out += "sections: none reporting\n";
  } else {
    for (const auto& [id, sec] : s.sections)
      out += fmt::format("section {}: {:<9} drives {}/{} enabled, {} faulted, max {:.2f} A, supply {:.1f} V\n", id,
                         sec.state, sec.drives_enabled, sec.drives, sec.drives_faulted, sec.max_abs_current_a,
                         sec.supply_voltage_v);
  }
  return out;
}

nlohmann::json render_json(const SystemStatus& s) {
  nlohmann::json j;
  if (s.installation) {
    const auto& i = *s.installation;
    j["installation"] = {{"name", i.name},         {"description", i.description}, {"domain_id", i.domain_id},
                         {"sections", i.sections}, {"coils", i.coils},             {"movers", i.movers}};
  } else {
    j["installation"] = nullptr;
  }
  j["services"] = nlohmann::json::array();
  for (const auto& svc : s.services)
    j["services"].push_back({{"instance", svc.instance}, {"service", svc.service}, {"state", svc.state},
                             {"host", svc.host}, {"pid", svc.pid}, {"detail", svc.detail}});
  j["movers"] = nlohmann::json::array();
  for (const auto& [id, m] : s.movers) {
    nlohmann::json mj{{"id", id}, {"has_pose", m.has_pose}, {"pose_valid", m.pose_valid}, {"pose_stale", m.pose_stale},
                      {"pose_source", m.pose_source}};
    if (m.has_pose && m.pose_valid)
      mj["pose"] = {{"x_mm", m.pose.x_m * 1e3},          {"y_mm", m.pose.y_m * 1e3},
                    {"z_mm", m.pose.z_m * 1e3},          {"alpha_deg", m.pose.alpha_rad * kRadToDeg},
                    {"beta_deg", m.pose.beta_rad * kRadToDeg}, {"gamma_deg", m.pose.gamma_rad * kRadToDeg}};
    if (m.has_controller)
      mj["controller"] = {{"state", m.controller_state},       {"shutoff_reason", m.shutoff_reason},
                          {"shutoff_section", m.shutoff_section}, {"max_abs_current_a", m.max_abs_current_a},
                          {"active_coils", m.active_coils},     {"saturated_coils", m.saturated_coils}};
    if (m.has_planner) mj["planner"] = m.planner_detail;
    j["movers"].push_back(mj);
  }
  j["sections"] = nlohmann::json::array();
  for (const auto& [id, sec] : s.sections)
    j["sections"].push_back({{"id", id},
                             {"state", sec.state},
                             {"drives", sec.drives},
                             {"drives_enabled", sec.drives_enabled},
                             {"drives_faulted", sec.drives_faulted},
                             {"max_abs_current_a", sec.max_abs_current_a},
                             {"supply_voltage_v", sec.supply_voltage_v}});
  return j;
}

}  // namespace mf::status
