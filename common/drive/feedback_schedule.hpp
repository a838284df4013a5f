#pragma once
// When an amplifier publishes its section's feedback on mf/coil_feedback, and which of those samples are section
// reports (the controller takes only those, through a writer-side content filter). Every other fieldbus cycle
// (1 kHz, the controller's rate) while current flows in a coil or the section follows targets; every report period
// while it rests at 0 A, since a resting section has nothing new to say to the plant. A change of the section's
// state or of a drive's state goes out at once, as a report; otherwise one sample every report period is one, so
// that the controller's report timeout (controller.section_report_timeout_s) still sees a dead rack PC.
// Allocation-free, for the fieldbus thread.
#include <array>
#include <cstdint>

#include "common/drive/backend.hpp"
#include "common/drive/section_controller.hpp"

namespace mf::drive {

inline constexpr int64_t kReportPeriodNs = 10'000'000;  // 100 Hz, well inside the controller's 25 ms timeout
inline constexpr float kRestingCurrentA = 1e-3f;         // below this in every coil, the section rests

struct FeedbackDecision {
  bool publish = false;
  bool report = false;
};

class FeedbackSchedule {
 public:
  // After cycle number `cycle` (from 1) of the fieldbus at `now_ns`.
  FeedbackDecision next(uint64_t cycle, int64_t now_ns, const SectionOutputs& out, const DriveFeedback* feedback,
                        int drives, double ticks_per_a);
  // The section rests: no targets followed, no self-test, every coil at 0 A, no state change for the last
  // kSettledCycles cycles. The fieldbus of a backend that allows it may then cycle slowly (SectionBackend::idle_cycle_s).
  bool resting() const { return settled_cycles_ >= kSettledCycles; }
  // The section follows targets and current flows in a coil: it holds a mover up (command_guard.hpp).
  bool carrying() const { return carrying_; }
  static constexpr int kSettledCycles = 20;

 private:
  int last_section_state_ = -1;
  std::array<DriveState, kMaxDrives> last_drive_state_{};
  int64_t last_report_ns_ = 0;
  int64_t last_publish_ns_ = 0;
  int settled_cycles_ = 0;
  bool carrying_ = false;
};

}  // namespace mf::drive
