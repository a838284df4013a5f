#include "common/drive/feedback_schedule.hpp"

#include <cmath>

namespace mf::drive {

FeedbackDecision FeedbackSchedule::next(uint64_t cycle, int64_t now_ns, const SectionOutputs& out,
                                        const DriveFeedback* fb, int drives, double ticks_per_a) {
  bool changed = static_cast<int>(out.state) != last_section_state_;
  last_section_state_ = static_cast<int>(out.state);
  bool flowing = false;
  for (int d = 0; d < drives; ++d) {
    changed = changed || fb[d].state != last_drive_state_[d];
    last_drive_state_[d] = fb[d].state;
    for (int o = 0; o < 2; ++o)
      flowing = flowing || std::abs(static_cast<double>(fb[d].actual_ticks[o]) / ticks_per_a) >= kRestingCurrentA;
  }
  const bool busy = out.state == SectionState::kActive || out.state == SectionState::kSelfTest || flowing;
  carrying_ = out.state == SectionState::kActive && flowing;
  settled_cycles_ = busy || changed ? 0 : settled_cycles_ + 1;

  FeedbackDecision d;
  const bool report_due = now_ns - last_report_ns_ >= kReportPeriodNs;
  if (busy) {
    d.publish = changed || cycle % 2 == 0;
    d.report = changed || (d.publish && report_due);
  } else {
    // Settling down to rest, the plant still gets it at 1 kHz until it is sure nothing moves.
    d.report = changed || report_due;
    d.publish = d.report || (!resting() && now_ns - last_publish_ns_ >= 1'000'000);
  }
  if (d.report) last_report_ns_ = now_ns;
  if (d.publish) last_publish_ns_ = now_ns;
  return d;
}

}  // namespace mf::drive
