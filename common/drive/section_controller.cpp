#include "common/drive/section_controller.hpp"

#include <algorithm>
#include <cmath>

namespace mf::drive {

const char* section_state_name(SectionState s) {
  switch (s) {
    case SectionState::kIdle: return "idle";
    case SectionState::kActive: return "active";
    case SectionState::kFailsafe: return "failsafe";
    case SectionState::kFault: return "fault";
    case SectionState::kSelfTest: return "self-test";
  }
  return "?";
}

void SectionController::configure(const SectionConfig& c) {
  config_ = c;
  config_.self_test.ticks_per_a = c.ticks_per_a;
  config_.self_test.cycle_s = c.cycle_s;
}

void SectionController::sequence_drives(const DriveFeedback* fb) {
  const bool reset = fault_reset_cycles_ > 0;
  for (int d = 0; d < config_.drive_count(); ++d) {
    DriveCommand& c = out_.commands[d];
    const DriveState s = fb[d].state;
    if (reset) {
      // A rising edge of bit 7 for one cycle, then the state machine again.
      c.control_word = fault_reset_cycles_ == 2 ? kControlFaultReset : kControlDisableVoltage;
      continue;
    }
    if (!drives_on_) {
      c.control_word = kControlDisableVoltage;
      continue;
    }
    c.control_word = enable_control_word(s);  // a faulted drive waits for a reset
  }
  if (fault_reset_cycles_ > 0) --fault_reset_cycles_;
}

const SectionOutputs& SectionController::update(const SectionInputs& in, const DriveFeedback* fb) {
  out_.events = SectionEvents{};
  const int coils = config_.coil_count, drives = config_.drive_count();
  if (in.request_drives_on) drives_on_ = true;
  if (in.request_drives_off) drives_on_ = false;
  if (in.request_fault_reset) fault_reset_cycles_ = 2;

  // Targets: check each (§4.3.1 limit; a non-finite value is a fault upstream) and keep them. A sample that
  // repeats the last cycle is not fresh: a stuck writer (or a transport replaying it) does not hold the deadline.
  const bool fresh = in.new_targets && in.target_a && !(ever_received_ && in.target_cycle == out_.applied_target_cycle);
  if (fresh) {
    since_target_ns_ = 0;
    ever_received_ = true;
    if (!in.target_enable) seen_disable_since_failsafe_ = true;
    enable_ = in.target_enable;
    out_.applied_target_cycle = in.target_cycle;
    for (int i = 0; i < coils; ++i) {
      float t = in.target_a[i];
      if (!std::isfinite(t)) {
        ++out_.rejected;
        if (!out_.events.non_finite) out_.events.first_bad_coil = i;
        out_.events.non_finite = true;
        t = 0;
      } else if (std::abs(t) > config_.target_limit_a) {
        ++out_.clamped;
        t = std::copysign(static_cast<float>(config_.target_limit_a), t);
      }
      target_[i] = t;
    }
  }
  // The deadline counts time between this loop's cycles, each gap at most two periods: a dead controller stops
  // the targets while the fieldbus keeps cycling, but a host that froze for some ms (the loop's timer skips the
  // lost cycles) is no fault of the controller's. DDS's own deadline miss (a wall-clock timer) is counted and
  // reported, not acted on.
  const int64_t cycle_ns = static_cast<int64_t>(config_.cycle_s * 1e9);
  if (!fresh && last_now_ns_ > 0)
    since_target_ns_ = std::min<int64_t>(since_target_ns_ + std::min(in.now_ns - last_now_ns_, 2 * cycle_ns), int64_t{1} << 50);
  last_now_ns_ = in.now_ns;
  const bool stale = !ever_received_ || !in.controller_alive ||
                     since_target_ns_ > static_cast<int64_t>(config_.target_deadline_s * 1e9);

  bool any_fault = false;
  for (int d = 0; d < drives; ++d) {
    if (fb[d].state == DriveState::kFault) {
      if (!any_fault) out_.events.first_faulted_drive = d;
      any_fault = true;
    }
  }

  if (in.request_self_test && out_.state != SectionState::kSelfTest) {
    test_.start(drives, config_.self_test);
    out_.state = SectionState::kSelfTest;
  }

  switch (out_.state) {
    case SectionState::kSelfTest:
      if (!test_.step(fb, out_.commands.data())) {
        out_.state = SectionState::kIdle;
        out_.events.self_test_done = true;
        drives_on_ = false;
      }
      out_.applied_a.fill(0);
      return out_;
    case SectionState::kIdle:
      if (any_fault) {
        out_.state = SectionState::kFault;
        out_.events.fault = true;
      } else if (!stale && enable_) {
        out_.state = SectionState::kActive;
      }
      break;
    case SectionState::kActive:
      if (any_fault) {
        out_.state = SectionState::kFault;
        out_.events.fault = true;
      } else if (stale && !enable_) {
        out_.state = SectionState::kIdle;  // released by its controller (0 A, enable low): nothing to fail safe
      } else if (stale) {
        out_.state = SectionState::kFailsafe;
        out_.events.failsafe_liveliness = !in.controller_alive;
        out_.events.failsafe_deadline = in.controller_alive;
        ramp_from_ = out_.applied_a;
        ramp_t_ = 0;
        seen_disable_since_failsafe_ = false;
      }
      break;
    case SectionState::kFailsafe:
      if (any_fault) {
        out_.state = SectionState::kFault;
        out_.events.fault = true;
      } else if (!stale && enable_ && seen_disable_since_failsafe_) {
        out_.state = SectionState::kActive;  // fresh targets, and the controller re-enabled
        out_.events.resumed = true;
      }
      break;
    case SectionState::kFault:
      // Drives latch their faults until a fault reset: the section follows them back.
      if (!any_fault && fault_reset_cycles_ == 0) out_.state = SectionState::kIdle;
      break;
  }

  sequence_drives(fb);
  for (int i = 0; i < coils; ++i) {
    float a = 0;
    if (out_.state == SectionState::kActive && enable_) a = target_[i];
    if (out_.state == SectionState::kFailsafe) {
      // Linear ramp to 0 A, reaching it within the fail-safe time.
      const double left = std::max(0.0, 1.0 - ramp_t_ / config_.failsafe_ramp_s);
      a = static_cast<float>(ramp_from_[i] * left);
    }
    out_.applied_a[i] = a;
    out_.commands[i / 2].target_ticks[i % 2] = static_cast<int32_t>(std::lround(a * config_.ticks_per_a));
  }
  if (out_.state == SectionState::kFailsafe) ramp_t_ += config_.cycle_s;
  return out_;
}

}  // namespace mf::drive
