#pragma once
// The automated amplifier test run before every levitation (thesis §3.4.1): each drive is enabled through its
// state machine, then +1 A and -1 A are sent to output 1 and to output 2, each ramped over 50 ms, held 10 ms and
// compared by a 10-sample moving average within 0.03 A, then ramped back to 0. The drives of a section are
// independent and are tested together. A drive that never enables, does not answer, has an open coil or its
// outputs swapped is named with the reason.
#include <array>
#include <cstdint>
#include <cstdio>
#include <string>

#include "common/drive/backend.hpp"

namespace mf::drive {

struct SelfTestParams {
  double ticks_per_a = 1496;
  double cycle_s = 0.0005;
  double test_current_a = 1.0;
  double ramp_s = 0.050;
  double hold_s = 0.010;
  double tolerance_a = 0.03;
  double enable_timeout_s = 0.1;
};

struct DriveVerdict {
  bool passed = false;
  char reason[96] = "";  // fixed size: the test runs on the fieldbus thread
};

class SelfTest {
 public:
  void start(int drive_count, const SelfTestParams& params);
  bool running() const { return running_; }
  // One fieldbus cycle: fills the commands from the feedback just received. Returns false when finished.
  bool step(const DriveFeedback* feedback, DriveCommand* commands);
  const DriveVerdict& verdict(int drive) const { return verdict_[drive]; }
  int drive_count() const { return drives_; }
  int failed() const;

 private:
  enum class Phase { kEnabling, kRampUp, kHold, kRampDown, kDone };
  struct Drive {
    Phase phase = Phase::kEnabling;
    int test = 0;       // 0: out1 +, 1: out1 -, 2: out2 +, 3: out2 -
    int tick = 0;       // cycles in this phase
    std::array<double, 10> window{};  // feedback of the tested output, A
    std::array<double, 10> other{};   // of the other output
    int filled = 0;
  };
  template <class... Args>
  void finish(int d, bool passed, const char* format, Args... args) {
    state_[d].phase = Phase::kDone;
    verdict_[d].passed = passed;
    std::snprintf(verdict_[d].reason, sizeof verdict_[d].reason, format, args...);
  }
  SelfTestParams p_;
  int drives_ = 0;
  bool running_ = false;
  std::array<Drive, kMaxDrives> state_{};
  std::array<DriveVerdict, kMaxDrives> verdict_{};
};

}  // namespace mf::drive
