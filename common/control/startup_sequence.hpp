#pragma once
// What `./magfloor up` does with no further command (thesis §3.2's operator sequence, automated): wait for every
// section's amplifier, run the automated amplifier test of §3.4.1, enable the drives ("Driver Enable"), start
// levitating ("Simulink Enable") with the integrators of all axes but z off, and once the mover is up and steady
// toggle them back on ("ki toggle"). The service carries each action out and reports what it saw.
#include <cstdint>

#include "common/control/controller.hpp"

namespace mf::control {

enum class StartupAction : uint8_t {
  kWait,            // nothing to do yet
  kRunSelfTest,     // send the self-test to every amplifier; report self_test_done()
  kEnableDrives,    // send "drives on" to every amplifier and enable the controller's drives
  kEnableControl,   // start levitating
  kEnableIntegrators,
  kDone,
  kFailed,          // see failure()
};

struct StartupObservation {
  int64_t now_ns = 0;
  int sections_reporting = 0;      // sections whose coil feedback has arrived
  int sections_total = 0;
  int sections_drives_enabled = 0; // sections with every drive operation-enabled
  bool pose_and_reference = false; // the controller has both, and a pose frame within the last few cycles
  bool levitating = false;         // active, off the stator, within the steady band of the reference
  bool shut_off = false;
};

struct StartupTimeouts {
  double amplifiers_s = 30;
  double drives_s = 5;
  double pose_s = 10;
  // Pose and reference arriving without a gap this long before lifting off: a plant or camera that has just started
  // sends its first frames unevenly (measured: the sim's plant thread began as the controller waited, and 11 ms after
  // it lifted off on the first frame the pose was 20 cycles stale: shut off while lifting off).
  double pose_steady_s = 0.5;
  double lift_off_s = 5;
  double steady_s = 0.3;  // levitating this long before the integrators come on
};

// "Up and steady" for the sequence: active, z within 0.5 mm and x, y within 2 mm of the reference.
inline bool steady_levitation(const ControllerOutputs& out) {
  return out.state == ControllerState::kActive && out.error[kZ] < 0.0005 && out.error[kZ] > -0.0005 &&
         out.error[kX] < 0.002 && out.error[kX] > -0.002 && out.error[kY] < 0.002 && out.error[kY] > -0.002;
}

class StartupSequence {
 public:
  explicit StartupSequence(const StartupTimeouts& t = {}) : t_(t) {}
  StartupAction next(const StartupObservation& o);
  void self_test_done(bool passed, const char* why);
  void action_taken(StartupAction a, int64_t now_ns);
  const char* failure() const { return failure_; }
  const char* stage_name() const;

 private:
  enum class Stage { kAmplifiers, kSelfTest, kDrives, kPose, kLiftOff, kSteady, kDone, kFailed } stage_ = Stage::kAmplifiers;
  StartupAction fail(const char* why);
  StartupTimeouts t_;
  int64_t stage_start_ns_ = -1;
  int64_t steady_since_ns_ = -1;
  int64_t pose_since_ns_ = -1;  // pose and reference fresh without a break since
  bool self_test_sent_ = false, self_test_result_ = false, self_test_passed_ = false;
  const char* failure_ = "";
};

}  // namespace mf::control
