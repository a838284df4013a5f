#include "common/translate/amplifier.hpp"

namespace mf::translate {

uint8_t section_state_code(mf::drive::SectionState s) {
  switch (s) {
    case mf::drive::SectionState::kIdle: return mf::msg::SECTION_IDLE;
    case mf::drive::SectionState::kActive: return mf::msg::SECTION_ACTIVE;
    case mf::drive::SectionState::kFailsafe: return mf::msg::SECTION_FAILSAFE;
    case mf::drive::SectionState::kFault: return mf::msg::SECTION_FAULT;
    case mf::drive::SectionState::kSelfTest: return mf::msg::SECTION_SELF_TEST;
  }
  return mf::msg::SECTION_FAULT;
}

uint8_t drive_state_code(mf::drive::DriveState s) {
  switch (s) {
    case mf::drive::DriveState::kNotReady: return mf::msg::DRIVE_NOT_READY;
    case mf::drive::DriveState::kSwitchOnDisabled: return mf::msg::DRIVE_SWITCH_ON_DISABLED;
    case mf::drive::DriveState::kReadyToSwitchOn: return mf::msg::DRIVE_READY_TO_SWITCH_ON;
    case mf::drive::DriveState::kSwitchedOn: return mf::msg::DRIVE_SWITCHED_ON;
    case mf::drive::DriveState::kOperationEnabled: return mf::msg::DRIVE_OPERATION_ENABLED;
    case mf::drive::DriveState::kFault: return mf::msg::DRIVE_FAULT;
    case mf::drive::DriveState::kOffline: return mf::msg::DRIVE_OFFLINE;
  }
  return mf::msg::DRIVE_OFFLINE;
}

void to_coil_feedback(const mf::drive::SectionConfig& c, const mf::drive::SectionOutputs& out,
                      const mf::drive::DriveFeedback* fb, uint64_t cycle, int64_t measured_ns, int64_t now_ns,
                      double supply_current_a, bool report, mf::msg::CoilFeedback& msg) {
  msg.section_id(static_cast<uint16_t>(c.section_id));
  msg.report(report);
  msg.stamp().measured_ns(measured_ns);
  msg.stamp().published_ns(now_ns);
  msg.cycle(cycle);
  msg.applied_target_cycle(out.applied_target_cycle);
  msg.state(section_state_code(out.state));
  msg.coil_count(static_cast<uint16_t>(c.coil_count));
  const int drives = c.drive_count();
  msg.drive_count(static_cast<uint16_t>(drives));
  float bus = 0;
  for (int i = 0; i < c.coil_count; ++i) {
    const auto& f = fb[i / 2];
    msg.measured_current_a()[i] = static_cast<float>(f.actual_ticks[i % 2] / c.ticks_per_a);
    msg.voltage_v()[i] = f.voltage_v[i % 2];
  }
  for (int d = 0; d < drives; ++d) {
    msg.drive_state()[d] = drive_state_code(fb[d].state);
    msg.drive_fault_code()[d] = fb[d].fault_code;
    bus = std::max(bus, fb[d].bus_voltage_v);
  }
  msg.supply_voltage_v(bus);
  msg.supply_current_a(static_cast<float>(supply_current_a));
  msg.clamped_targets(out.clamped);
  msg.rejected_targets(out.rejected);
}

}  // namespace mf::translate
