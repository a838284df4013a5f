#pragma once
// The automatic shut-offs (thesis §3.4.2), checked every cycle while levitating. The first that trips latches the
// controller off (every coil to 0 A) until an explicit reset ("Auto Disable Reset").
#include <cstdint>
#include <string>

#include "common/control/coil_selection.hpp"
#include "common/control/types.hpp"

namespace mf::control {

// Values as on mf/controller/status (SHUTOFF_* in idl/controller.idl).
enum class Shutoff : uint8_t {
  kNone = 0,
  kPoseStale = 1,
  kXyError = 2,
  kYawError = 3,
  kCoilsOutOfRange = 4,
  kRampLag = 5,
  kPoseInvalid = 6,
  kSectionFault = 7,
  kOperator = 8,
  kAllocation = 9,  // too few coils under the mover to make the wrench (Gamma singular)
  kSectionSilent = 10,
  kSectionNotDriving = 11,
};
const char* shutoff_name(Shutoff s);
// A shut-off about one section names it (shutoff_section on mf/controller/status).
bool shutoff_names_section(Shutoff s);
// The offending quantity of a shut-off (SafetyVerdict::value) as an operator reads it, with its unit:
// "20 cycles without a new frame", "31.2 mm", "47.9 deg", "14 coils", "section 3"; "" when there is none.
std::string shutoff_detail(Shutoff s, double value, int section);

struct SafetySettings {
  int stale_cycles = 5;             // (1): 5 frames, in controller cycles (10 with the 500 Hz lasers)
  double max_xy_error_m = 0.025;    // (2): 10 mm with lasers
  double max_yaw_error_rad = 0.0872664626;  // (3): 5 deg
  int max_coils_out_of_range = 12;  // (4)
  double model_cz_min_m = -0.008;   // (4): the model's valid cz range
  double model_cz_max_m = 0.0;
  double max_ramp_lag_m = 0.02;     // behind a moving reference by more than this
  // An engaged section whose report has not come for this many cycles has failed as far as the controller can
  // tell: its amplifier's host or link is gone (it has gone fail-safe on its own by then).
  int section_silent_cycles = 25;
};

struct SafetyInputs {
  bool pose_valid = false;
  bool pose_stale = false;       // the fusion service's own staleness flag
  int cycles_since_new_frame = 0;
  const Vector6* measured = nullptr;
  const Vector6* reference = nullptr;
  const Vector6* reference_velocity = nullptr;
  const ActiveCoils* active = nullptr;  // with their positions in global coordinates
};

struct SafetyVerdict {
  Shutoff reason = Shutoff::kNone;
  int coils_out_of_range = 0;
  double value = 0;  // the offending quantity (m, rad or a count), for the event text
};

class SafetyMonitor {
 public:
  void configure(const SafetySettings& s) { s_ = s; }
  const SafetySettings& settings() const { return s_; }
  SafetyVerdict check(const SafetyInputs& in) const;
  // (4): active coils whose top centre, in mover coordinates, lies outside the model's cz range.
  int coils_out_of_range(const Vector6& pose, const ActiveCoils& active) const;

 private:
  SafetySettings s_;
};

}  // namespace mf::control
