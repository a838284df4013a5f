#pragma once
// One mover's 1 kHz controller (thesis ch. 4, §7.1): six PIDs on the global 6-D error with the Fz bias and the
// feed-forward effort (§4.1), the derivative of Algorithm 4.1 or the state estimator (§7.1), coil-height
// compensation of z_ref (§4.4.2), coil selection and the wrench allocation (§4.3), and the shut-offs (§3.4.2).
// Lifecycle: idle -> drives enabled -> active (levitating) -> shut off (latched) -> reset -> drives enabled.
// update() allocates nothing and returns codes, never throws.
#include <string>
#include <vector>

#include "common/control/allocation.hpp"
#include "common/control/coil_selection.hpp"
#include "common/control/derivative.hpp"
#include "common/control/safety.hpp"
#include "common/control/state_estimator.hpp"
#include "common/geometry/yaw_unwrap.hpp"
#include "common/magnetics/harmonic_model.hpp"

namespace mf::control {

// Values as on mf/controller/status (CONTROLLER_* in idl/controller.idl).
enum class ControllerState : uint8_t { kIdle = 0, kDrivesEnabled = 1, kActive = 2, kShutOff = 3 };
const char* controller_state_name(ControllerState s);

// What an amplifier says of its section (SECTION_* in idl/coils.idl).
// A section just engaged leaves fail-safe when it sees enabled targets after a disable (drive/section_controller):
// for the round trip of that, its reports may still say fail-safe. Only after this many cycles engaged does a
// fail-safe or fault report, or silence, shut the mover off.
inline constexpr int kSectionEngageGraceCycles = 10;

enum class SectionReport : uint8_t { kUnknown = 255, kIdle = 0, kActive = 1, kFailsafe = 2, kFault = 3, kSelfTest = 4 };

struct PidGains {
  Vector6 kp = Vector6::Zero(), ki = Vector6::Zero(), kd = Vector6::Zero();
};

struct ControllerSettings {
  double period_s = 0.001;
  PidGains gains;                 // Table 4.1
  double fz_bias_n = 62;          // §4.1: the mover's weight
  double landing_speed_m_per_s = 0.003;  // land(): how fast the z reference sinks
  DerivativeSettings derivative;
  EstimatorSettings estimator;
  bool estimator_enabled = false;
  AllocationSettings allocation;
  double activation_square_m = 0.4064;
  int max_active_coils = 36;
  SafetySettings safety;
  double coil_resistance_ohm = 2.6;
  double travel_limit_x_m = 1e9, travel_limit_y_m = 1e9;  // the mover's centre must stay within +- these
  double gain_change_min_factor = 0.25, gain_change_max_factor = 4;  // of the configured gains
};

struct ControllerInputs {
  bool pose_valid = false;
  bool pose_stale = false;
  uint32_t frame = 0;                 // the sensor's frame counter
  Vector6 pose = Vector6::Zero();     // measured, global; gamma unwrapped or wrapped
  bool reference_valid = false;
  Vector6 reference = Vector6::Zero();           // z is the gap before coil-height correction
  Vector6 reference_velocity = Vector6::Zero();
  Vector6 feedforward = Vector6::Zero();         // ILC effort, global
};

// A section this cycle: publish its targets (enable true), or release it once (enable false, 0 A) when the mover
// has left it or the controller stopped; sections neither are not published.
struct SectionCommand {
  int section_id = 0;
  bool publish = false;
  bool enable = false;
};

struct ControllerOutputs {
  uint64_t cycle = 0;
  ControllerState state = ControllerState::kIdle;
  Shutoff shutoff = Shutoff::kNone;
  int shutoff_section = -1;
  double shutoff_value = 0;
  bool shutoff_now = false;          // the shut-off tripped this cycle (the service posts its event)
  bool landed_now = false;           // a controlled landing ended this cycle: the mover rests, 0 A
  bool reference_refused = false;    // this cycle's reference was off the stator or not finite: the last one held
  Vector6 reference_used = Vector6::Zero();  // z raised by the coil height
  Vector6 measured = Vector6::Zero();        // gamma unwrapped
  Vector6 controlled = Vector6::Zero();      // what P and I acted on: the measurement, or the estimate
  Vector6 error = Vector6::Zero();
  Vector6 effort_p = Vector6::Zero(), effort_i = Vector6::Zero(), effort_d = Vector6::Zero(),
          effort_ff = Vector6::Zero();
  Wrench6 wrench_in_global = Wrench6::Zero();
  Wrench6 wrench_in_mover = Wrench6::Zero();
  ActiveCoils active;
  AllocationResult allocation;
  double max_abs_current_a = 0;
  double coil_power_w = 0;
  int coils_out_of_range = 0;
  bool ki_enabled = true;
  int section_count = 0;
  const SectionCommand* sections = nullptr;  // section_count of them
};

class Controller {
 public:
  // Start-up: throws std::invalid_argument on settings that cannot work.
  void configure(const ControllerSettings& s, const mf::magnetics::HarmonicModel* model, const mf::stator::CoilMap* map);
  const ControllerSettings& settings() const { return s_; }

  const ControllerOutputs& update(const ControllerInputs& in);
  const ControllerOutputs& output() const { return out_; }

  // Section reports from the amplifiers (their coil feedback), by section id; `drives_enabled`: every drive of the
  // section says operation enabled.
  void set_section_report(int section_id, SectionReport report, bool drives_enabled = true);

  // Commands. Each returns an empty string when done, else why it was refused.
  std::string enable_drives();
  std::string disable_drives();
  std::string enable_control();       // "Simulink Enable": start levitating
  std::string disable_control();      // back to drives enabled, coils to 0 A (an operator shut-off is not latched)
  // A controlled landing: the z reference sinks until the mover rests on the cover sheet, then disable_control().
  // Empty when it started, or when nothing levitates (nothing to land).
  std::string land();
  bool landing() const { return landing_; }
  std::string set_ki_enabled(bool on);  // the "ki toggle": integrators of all axes but z
  std::string reset();                // "Auto Disable Reset" of a latched shut-off
  // A gain change (kind "kp", "ki" or "kd"), finite and within the configured factors of the installation's gain.
  std::string set_gain(const std::string& kind, int axis, double value);
  void set_estimator_enabled(bool on);
  void trip(Shutoff reason, int section = -1);  // a shut-off from outside the core (e.g. the operator)

 private:
  Shutoff section_failure(size_t slot, bool silent) const;
  void start_levitation();
  void land_step();
  void run_pids(const Vector6& x_for_pi, const Vector6& d_error_rate, const Vector6& reference);
  void allocate(const Vector6& pose_for_gamma);
  void plan_sections(bool energise);
  void zero_outputs();
  int section_slot(int section_id) const;

  ControllerSettings s_;
  PidGains configured_gains_;
  const mf::magnetics::HarmonicModel* model_ = nullptr;
  const mf::stator::CoilMap* map_ = nullptr;
  Derivative derivative_;
  StateEstimator estimator_;
  CoilSelector selector_;
  WrenchAllocator allocator_;
  SafetyMonitor safety_;
  mf::geometry::YawUnwrap yaw_;
  double height_x_ = 0, height_y_ = 0, reference_height_m_ = 0;  // the coil height under the last reference
  bool height_known_ = false;
  mf::magnetics::WrenchMatrix gamma_;
  Vector6 integral_ = Vector6::Zero();
  Vector6 last_reference_ = Vector6::Zero();
  Vector6 last_velocity_ = Vector6::Zero();
  Vector6 last_feedforward_ = Vector6::Zero();
  bool have_reference_ = false;
  bool ki_enabled_ = true;
  uint32_t last_frame_ = 0;
  bool have_frame_ = false;
  int cycles_since_new_frame_ = 0;
  std::vector<int> section_ids_;
  bool landing_ = false;
  double landing_offset_m_ = 0;  // the landing's lowering of the z reference so far (negative)
  std::vector<SectionReport> reports_;
  std::vector<bool> drives_enabled_;
  std::vector<int> cycles_since_report_;  // per section slot; reset by set_section_report
  std::vector<bool> engaged_;
  std::vector<int> engaged_cycles_;  // cycles each section has been engaged without a break
  std::vector<bool> followed_;       // the section reported active since it was engaged
  std::vector<int> release_left_;
  std::vector<int> slot_of_id_;
  std::vector<SectionCommand> commands_;
  ControllerOutputs out_;
};

}  // namespace mf::control
