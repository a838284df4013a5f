#include "common/translate/enum_legend.hpp"

#include <regex>

#include "coils.h"
#include "common/translate/status.hpp"
#include "reference.h"

namespace mf::translate {
namespace {

const char* drive_state_name(uint8_t s) {
  switch (s) {
    case mf::msg::DRIVE_NOT_READY: return "not-ready";
    case mf::msg::DRIVE_SWITCH_ON_DISABLED: return "switch-on-disabled";
    case mf::msg::DRIVE_READY_TO_SWITCH_ON: return "ready-to-switch-on";
    case mf::msg::DRIVE_SWITCHED_ON: return "switched-on";
    case mf::msg::DRIVE_OPERATION_ENABLED: return "operation-enabled";
    case mf::msg::DRIVE_FAULT: return "fault";
    case mf::msg::DRIVE_OFFLINE: return "offline";
    default: return "unknown";
  }
}

const char* planner_mode_name(uint8_t m) {
  switch (m) {
    case mf::msg::PLANNER_IDLE: return "idle";
    case mf::msg::PLANNER_MOVING: return "moving";
    case mf::msg::PLANNER_SHAPE: return "shape";
    case mf::msg::PLANNER_APPROACH: return "approach";
    case mf::msg::PLANNER_PLAYING: return "playing";
    default: return "unknown";
  }
}

// Every value from 0 that has a name, up to the first named as a value out of range is (255).
std::string legend(const char* (*name)(uint8_t), const char* none = nullptr) {
  const std::string out_of_range = name(255);
  std::string out;
  for (int v = 0; v < 255; ++v) {
    std::string n = name(static_cast<uint8_t>(v));
    if (v == 0 && n.empty() && none) n = none;
    if ((v > 0 && n == out_of_range) || n.empty()) break;
    out += (out.empty() ? "" : "; ") + std::to_string(v) + " " + n;
  }
  return out;
}

}  // namespace

std::string enum_legend(const std::string& topic, const std::string& field_path) {
  static const std::regex index(R"(\[\d+\])");
  const std::string field = std::regex_replace(field_path, index, "");
  if (topic == "mf/coil_feedback" && field == "state") return legend(section_state_name);
  if (topic == "mf/coil_feedback" && field == "drive_state") return legend(drive_state_name);
  if ((topic == "mf/controller/status" || topic == "mf/controller/state") && field == "state")
    return legend(controller_state_name);
  if ((topic == "mf/controller/status" || topic == "mf/controller/state") && field == "shutoff_reason")
    return legend(shutoff_reason_name, "none");
  if (topic == "mf/pose" && field == "source") return legend(pose_source_name);
  if (topic == "mf/planner/state" && field == "mode") return legend(planner_mode_name);
  return "";
}

}  // namespace mf::translate
