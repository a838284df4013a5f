#pragma once
// The CiA 402 drive state machine the iPOS8010 amplifiers follow (thesis §3.2): control words from the master
// move a drive through switch on disabled -> ready to switch on -> switched on -> operation enabled; a fault
// latches until a fault reset (rising edge of bit 7).
#include <cstdint>

namespace mf::drive {

enum class DriveState : uint8_t {
  kNotReady,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kFault,
  kOffline,  // no answer on the fieldbus
};

inline constexpr uint16_t kControlDisableVoltage = 0x0000;
inline constexpr uint16_t kControlShutdown = 0x0006;
inline constexpr uint16_t kControlSwitchOn = 0x0007;
inline constexpr uint16_t kControlEnableOperation = 0x000F;
inline constexpr uint16_t kControlFaultReset = 0x0080;

enum FaultCode : uint16_t {
  kFaultNone = 0,
  kFaultUndervoltage = 0x3220,   // DC bus lost: the supply cut out
  kFaultOvercurrent = 0x2320,    // output short or fuse blown
};

// One fieldbus cycle of the state machine: `fault` is a fault condition present now.
DriveState next_state(DriveState state, uint16_t control_word, uint16_t previous_control_word, bool fault);

// The control word that moves a drive one step towards operation enabled (shutdown, switch on, enable
// operation); a faulted drive is held (disable voltage) until the caller decides on a fault reset.
inline uint16_t enable_control_word(DriveState s) {
  switch (s) {
    case DriveState::kSwitchOnDisabled: return kControlShutdown;
    case DriveState::kReadyToSwitchOn: return kControlSwitchOn;
    case DriveState::kFault: return kControlDisableVoltage;
    default: return kControlEnableOperation;
  }
}

// The CiA 402 status word of a state (bits: 0 ready to switch on, 1 switched on, 2 operation enabled, 3 fault,
// 4 voltage enabled, 6 switch on disabled).
uint16_t status_word(DriveState state);

const char* state_name(DriveState state);

}  // namespace mf::drive
