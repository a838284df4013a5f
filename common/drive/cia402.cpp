#include "common/drive/cia402.hpp"

namespace mf::drive {

DriveState next_state(DriveState s, uint16_t cw, uint16_t prev_cw, bool fault) {
  if (s == DriveState::kOffline) return s;
  if (fault) return DriveState::kFault;
  const bool fault_reset_edge = (cw & kControlFaultReset) && !(prev_cw & kControlFaultReset);
  const uint16_t command = cw & 0x000F;
  switch (s) {
    case DriveState::kNotReady: return DriveState::kSwitchOnDisabled;  // self-initialisation done
    case DriveState::kFault: return fault_reset_edge ? DriveState::kSwitchOnDisabled : DriveState::kFault;
    case DriveState::kSwitchOnDisabled:
      return command == kControlShutdown ? DriveState::kReadyToSwitchOn : s;
    case DriveState::kReadyToSwitchOn:
      if (command == kControlSwitchOn) return DriveState::kSwitchedOn;
      if (command == kControlEnableOperation) return DriveState::kSwitchedOn;  // one step at a time
      return (command & 0x2) ? s : DriveState::kSwitchOnDisabled;
    case DriveState::kSwitchedOn:
      if (command == kControlEnableOperation) return DriveState::kOperationEnabled;
      if (command == kControlShutdown) return DriveState::kReadyToSwitchOn;
      return (command & 0x2) ? s : DriveState::kSwitchOnDisabled;
    case DriveState::kOperationEnabled:
      if (command == kControlEnableOperation) return s;
      if (command == kControlSwitchOn) return DriveState::kSwitchedOn;
      if (command == kControlShutdown) return DriveState::kReadyToSwitchOn;
      return DriveState::kSwitchOnDisabled;
    case DriveState::kOffline: return s;
  }
  return s;
}

uint16_t status_word(DriveState s) {
  switch (s) {
    case DriveState::kNotReady: return 0x0000;
    case DriveState::kSwitchOnDisabled: return 0x0040;
    case DriveState::kReadyToSwitchOn: return 0x0021;
    case DriveState::kSwitchedOn: return 0x0033;
    case DriveState::kOperationEnabled: return 0x0037;
    case DriveState::kFault: return 0x0008;
    case DriveState::kOffline: return 0x0000;
  }
  return 0;
}

const char* state_name(DriveState s) {
  switch (s) {
    case DriveState::kNotReady: return "not ready";
    case DriveState::kSwitchOnDisabled: return "switch on disabled";
    case DriveState::kReadyToSwitchOn: return "ready to switch on";
    case DriveState::kSwitchedOn: return "switched on";
    case DriveState::kOperationEnabled: return "operation enabled";
    case DriveState::kFault: return "fault";
    case DriveState::kOffline: return "offline";
  }
  return "?";
}

}  // namespace mf::drive
