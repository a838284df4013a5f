#pragma once
// Contract samples -> the status model of common/status, and the installation -> its mf/system/installation sample.
#include <cstdint>

#include "coils.h"
#include "common/config/magfloor_config.pb.h"
#include "common/status/system_status.hpp"
#include "controller.h"
#include "pose.h"
#include "reference.h"
#include "system.h"

namespace mf::translate {

void apply(const mf::msg::InstallationInfo& msg, mf::status::SystemStatus& status);
void apply(const mf::msg::ServiceState& msg, mf::status::SystemStatus& status);
void remove_service(const std::string& instance, mf::status::SystemStatus& status);
void apply(const mf::msg::MoverPose& msg, mf::status::SystemStatus& status);
void apply(const mf::msg::ControllerStatus& msg, mf::status::SystemStatus& status);
void apply(const mf::msg::CoilFeedback& msg, mf::status::SystemStatus& status);
void apply(const mf::msg::PlannerState& msg, mf::status::SystemStatus& status);

mf::msg::InstallationInfo to_installation_info(const mf::config::Installation& installation, uint32_t domain_id,
                                               int64_t now_ns);

const char* lifecycle_name(mf::msg::Lifecycle state);
const char* pose_source_name(uint8_t source);
const char* controller_state_name(uint8_t state);
const char* shutoff_reason_name(uint8_t reason);  // "" for SHUTOFF_NONE
const char* section_state_name(uint8_t state);

}  // namespace mf::translate
