#pragma once
// A section's state <-> mf/coil_targets and mf/coil_feedback.
#include <algorithm>

#include "coils.h"
#include "common/drive/section_controller.hpp"

namespace mf::translate {

uint8_t section_state_code(mf::drive::SectionState state);
uint8_t drive_state_code(mf::drive::DriveState state);

// Fills the feedback sample from the section's outputs and its drives' feedback (measured currents at the
// nominal tick scale). `supply_current_a` is this section's own draw; `report`: a section report (feedback_schedule.hpp).
void to_coil_feedback(const mf::drive::SectionConfig& config, const mf::drive::SectionOutputs& out,
                      const mf::drive::DriveFeedback* feedback, uint64_t cycle, int64_t measured_ns, int64_t now_ns,
                      double supply_current_a, bool report, mf::msg::CoilFeedback& msg);

}  // namespace mf::translate
