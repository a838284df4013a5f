#include "common/drive/self_test.hpp"

#include <cmath>
#include <cstdio>

namespace mf::drive {

void SelfTest::start(int drive_count, const SelfTestParams& params) {
  p_ = params;
  drives_ = drive_count;
  running_ = true;
  for (int d = 0; d < drives_; ++d) {
    state_[d] = Drive{};
    verdict_[d] = DriveVerdict{};
  }
}

int SelfTest::failed() const {
  int n = 0;
  for (int d = 0; d < drives_; ++d) n += !verdict_[d].passed;
  return n;
}

bool SelfTest::step(const DriveFeedback* fb, DriveCommand* cmd) {
  if (!running_) return false;
  const int ramp = static_cast<int>(std::lround(p_.ramp_s / p_.cycle_s));
  const int hold = static_cast<int>(std::lround(p_.hold_s / p_.cycle_s));
  bool any = false;
  for (int d = 0; d < drives_; ++d) {
    Drive& s = state_[d];
    DriveCommand& c = cmd[d];
    c.target_ticks[0] = c.target_ticks[1] = 0;
    if (s.phase == Phase::kDone) {
      c.control_word = kControlDisableVoltage;
      continue;
    }
    any = true;
    ++s.tick;
    if (fb[d].state == DriveState::kOffline) {
      finish(d, false, "no communication with the drive");
      continue;
    }
    if (s.phase != Phase::kEnabling && fb[d].state == DriveState::kFault) {
      finish(d, false, "drive faulted during the test (code 0x%04x)", static_cast<unsigned>(fb[d].fault_code));
      continue;
    }
    if (s.phase == Phase::kEnabling) {
      const DriveState st = fb[d].state;
      c.control_word = st == DriveState::kFault ? kControlFaultReset : enable_control_word(st);
      if (st == DriveState::kOperationEnabled) {
        s.phase = Phase::kRampUp;
        s.tick = 0;
      } else if (s.tick * p_.cycle_s > p_.enable_timeout_s) {
        finish(d, false, "never enabled (stuck in %s)", state_name(st));
      }
      continue;
    }
    c.control_word = kControlEnableOperation;
    const int out = s.test / 2;
    const double sign = (s.test % 2 == 0) ? 1.0 : -1.0;
    double level = 0;
    if (s.phase == Phase::kRampUp) level = std::min(1.0, static_cast<double>(s.tick) / ramp);
    if (s.phase == Phase::kHold) level = 1.0;
    if (s.phase == Phase::kRampDown) level = std::max(0.0, 1.0 - static_cast<double>(s.tick) / ramp);
    const double target = sign * p_.test_current_a * level;
    c.target_ticks[out] = static_cast<int32_t>(std::lround(target * p_.ticks_per_a));
    if (s.phase == Phase::kHold) {
      s.window[s.filled % 10] = fb[d].actual_ticks[out] / p_.ticks_per_a;
      s.other[s.filled % 10] = fb[d].actual_ticks[1 - out] / p_.ticks_per_a;
      ++s.filled;
    }
    if (s.phase == Phase::kRampUp && s.tick >= ramp) {
      s.phase = Phase::kHold;
      s.tick = 0;
      s.filled = 0;
    } else if (s.phase == Phase::kHold && s.tick >= hold) {
      double avg = 0, avg_other = 0;
      for (int k = 0; k < 10; ++k) {
        avg += s.window[k] / 10;
        avg_other += s.other[k] / 10;
      }
      const double want = sign * p_.test_current_a;
      if (std::abs(avg) < 0.1 * p_.test_current_a && std::abs(avg_other - want) < 0.1 * p_.test_current_a) {
        finish(d, false, out == 0 ? "outputs swapped: output 1's target flowed in output 2 (%.2f A)"
                                  : "outputs swapped: output 2's target flowed in output 1 (%.2f A)",
               avg_other);
        continue;
      }
      if (std::abs(avg) < 0.1 * p_.test_current_a) {
        finish(d, false, out == 0 ? "output 1 open: %.2f A of %+.2f A" : "output 2 open: %.2f A of %+.2f A", avg, want);
        continue;
      }
      if (std::abs(avg - want) > p_.tolerance_a) {
        finish(d, false, out == 0 ? "output 1 read %.3f A of %+.2f A" : "output 2 read %.3f A of %+.2f A", avg, want);
        continue;
      }
      s.phase = Phase::kRampDown;
      s.tick = 0;
    } else if (s.phase == Phase::kRampDown && s.tick >= ramp) {
      if (++s.test == 4) {
        finish(d, true, "passed");
        continue;
      }
      s.phase = Phase::kRampUp;
      s.tick = 0;
    }
  }
  if (!any) running_ = false;
  return running_;
}

}  // namespace mf::drive
