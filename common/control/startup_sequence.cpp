#include "common/control/startup_sequence.hpp"

namespace mf::control {

const char* StartupSequence::stage_name() const {
  switch (stage_) {
    case Stage::kAmplifiers: return "waiting for the amplifiers";
    case Stage::kSelfTest: return "amplifier self-test";
    case Stage::kDrives: return "enabling the drives";
    case Stage::kPose: return "waiting for pose and reference";
    case Stage::kLiftOff: return "lifting off";
    case Stage::kSteady: return "settling";
    case Stage::kDone: return "levitating";
    case Stage::kFailed: return "start-up failed";
  }
  return "?";
}

StartupAction StartupSequence::fail(const char* why) {
  stage_ = Stage::kFailed;
  failure_ = why;
  return StartupAction::kFailed;
}

void StartupSequence::self_test_done(bool passed, const char* why) {
  self_test_result_ = true;
  self_test_passed_ = passed;
  if (!passed) failure_ = why;
}

void StartupSequence::action_taken(StartupAction a, int64_t now) {
  switch (a) {
    case StartupAction::kRunSelfTest: self_test_sent_ = true; break;
    case StartupAction::kEnableDrives: stage_ = Stage::kDrives; stage_start_ns_ = now; break;
    case StartupAction::kEnableControl: stage_ = Stage::kLiftOff; stage_start_ns_ = now; break;
    case StartupAction::kEnableIntegrators: stage_ = Stage::kDone; break;
    default: break;
  }
}

StartupAction StartupSequence::next(const StartupObservation& o) {
  if (stage_start_ns_ < 0) stage_start_ns_ = o.now_ns;
  const double in_stage_s = static_cast<double>(o.now_ns - stage_start_ns_) * 1e-9;
  if (o.shut_off && (stage_ == Stage::kLiftOff || stage_ == Stage::kSteady)) return fail("shut off while lifting off");
  switch (stage_) {
    case Stage::kAmplifiers:
      if (o.sections_total > 0 && o.sections_reporting == o.sections_total) {
        stage_ = Stage::kSelfTest;
        return StartupAction::kRunSelfTest;
      }
      return in_stage_s > t_.amplifiers_s ? fail("not every section's amplifier reported") : StartupAction::kWait;
    case Stage::kSelfTest:
      if (!self_test_sent_) return StartupAction::kRunSelfTest;
      if (!self_test_result_) return StartupAction::kWait;
      if (!self_test_passed_) return fail(failure_);
      return StartupAction::kEnableDrives;
    case Stage::kDrives:
      if (o.sections_drives_enabled == o.sections_total) {
        stage_ = Stage::kPose;
        stage_start_ns_ = o.now_ns;
        return StartupAction::kWait;
      }
      return in_stage_s > t_.drives_s ? fail("the drives did not all reach operation enabled") : StartupAction::kWait;
    case Stage::kPose:
      // Steady: pose and reference fresh without a break for pose_steady_s; a break starts the wait again.
      if (!o.pose_and_reference) pose_since_ns_ = -1;
      else if (pose_since_ns_ < 0) pose_since_ns_ = o.now_ns;
      if (pose_since_ns_ >= 0 && static_cast<double>(o.now_ns - pose_since_ns_) * 1e-9 >= t_.pose_steady_s)
        return StartupAction::kEnableControl;
      return in_stage_s > t_.pose_s ? fail("no steady pose or no reference") : StartupAction::kWait;
    case Stage::kLiftOff:
      if (o.levitating) {
        stage_ = Stage::kSteady;
        steady_since_ns_ = o.now_ns;
        return StartupAction::kWait;
      }
      return in_stage_s > t_.lift_off_s ? fail("the mover did not lift off") : StartupAction::kWait;
    case Stage::kSteady:
      if (!o.levitating) {
        steady_since_ns_ = o.now_ns;
        return in_stage_s > t_.lift_off_s + 5 ? fail("the mover did not settle") : StartupAction::kWait;
      }
      return static_cast<double>(o.now_ns - steady_since_ns_) * 1e-9 >= t_.steady_s ? StartupAction::kEnableIntegrators : StartupAction::kWait;
    case Stage::kDone: return StartupAction::kDone;
    case Stage::kFailed: return StartupAction::kFailed;
  }
  return StartupAction::kWait;
}

}  // namespace mf::control
