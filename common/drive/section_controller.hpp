#pragma once
// What an amplifier does for its stator section each fieldbus cycle (thesis §3.4, the MagFloor design): drives
// enabled and disabled through their state machines on request, the controller's targets checked (clamped above
// the limit, zeroed and reported when not finite) and sent as ticks, and the fail-safe: when targets stop coming
// within the deadline, or the controller's liveliness is lost, every coil ramps to 0 A within 2 ms and stays there
// until fresh targets arrive and the controller has re-enabled (its enable flag seen low, then high). A section
// its controller released (last targets with enable low) simply returns to idle when they stop coming. A drive
// fault holds the section at 0 A until a fault reset. The self-test (§3.4.1) runs from here too.
// Allocation-free: fixed arrays, no strings.
#include <array>
#include <cstdint>

#include "common/drive/backend.hpp"
#include "common/drive/self_test.hpp"

namespace mf::drive {

inline constexpr int kMaxCoils = 2 * kMaxDrives;

struct SectionConfig {
  int section_id = 0;
  int coil_count = 64;
  double ticks_per_a = 1496;       // §3.4.1
  double target_limit_a = 9;       // §4.3.1
  double failsafe_ramp_s = 0.002;
  double target_deadline_s = 0.005;
  double cycle_s = 0.0005;
  SelfTestParams self_test;
  int drive_count() const { return (coil_count + 1) / 2; }
};

enum class SectionState : uint8_t { kIdle, kActive, kFailsafe, kFault, kSelfTest };

struct SectionInputs {
  int64_t now_ns = 0;
  bool new_targets = false;           // a sample of this section's targets arrived this cycle
  const float* target_a = nullptr;    // its currents, coil_count of them
  bool target_enable = false;         // the controller's enable flag in it
  uint64_t target_cycle = 0;          // the controller's cycle counter: a repeated value is not a new sample
  bool controller_alive = true;       // liveliness of the controller
  bool request_drives_on = false;     // operator: enable / disable the drives (edges)
  bool request_drives_off = false;
  bool request_fault_reset = false;
  bool request_self_test = false;
};

// What happened this cycle that the service reports as events (at most one of each kind a cycle).
struct SectionEvents {
  bool failsafe_deadline = false;
  bool failsafe_liveliness = false;
  bool resumed = false;
  bool fault = false;          // a drive went to fault (first_faulted_drive names one)
  int first_faulted_drive = -1;
  bool non_finite = false;     // a NaN/inf target was zeroed (first_bad_coil names one)
  int first_bad_coil = -1;
  bool self_test_done = false;
};

struct SectionOutputs {
  SectionState state = SectionState::kIdle;
  std::array<DriveCommand, kMaxDrives> commands{};
  std::array<float, kMaxCoils> applied_a{};  // the targets in effect, A
  uint64_t applied_target_cycle = 0;
  uint32_t clamped = 0;                      // since start
  uint32_t rejected = 0;
  SectionEvents events;
};

class SectionController {
 public:
  void configure(const SectionConfig& config);
  const SectionConfig& config() const { return config_; }
  const SectionOutputs& update(const SectionInputs& in, const DriveFeedback* feedback);
  const SelfTest& self_test() const { return test_; }
  bool drives_requested_on() const { return drives_on_; }

 private:
  void sequence_drives(const DriveFeedback* feedback);
  SectionConfig config_;
  SectionOutputs out_;
  std::array<float, kMaxCoils> target_{};  // last accepted targets, A
  std::array<float, kMaxCoils> ramp_from_{};
  int64_t since_target_ns_ = 0;
  int64_t last_now_ns_ = 0;
  bool ever_received_ = false;
  bool enable_ = false;
  bool seen_disable_since_failsafe_ = false;
  double ramp_t_ = 0;
  bool drives_on_ = false;
  int fault_reset_cycles_ = 0;
  SelfTest test_;
};

const char* section_state_name(SectionState state);

}  // namespace mf::drive
