#pragma once
// The planner core's inputs and outputs <-> mf/pose, mf/reference and mf/planner/state.
#include <optional>

#include "common/planner/planner.hpp"
#include "pose.h"
#include "reference.h"

namespace mf::translate {

// A valid, finite pose becomes the planner's measurement; anything else leaves the previous one in place.
void pose_input(const mf::msg::MoverPose& msg, mf::planner::PlannerInputs& in);
void to_reference(const mf::planner::PlannerOutput& out, int64_t now_ns, mf::msg::Reference& msg);
void to_planner_state(uint16_t mover_id, const mf::planner::PlannerOutput& out, int iteration, int iterations_total,
                      const std::optional<mf::planner::IlcSummary>& last, int64_t now_ns, mf::msg::PlannerState& msg);
uint8_t planner_mode_code(mf::planner::Mode mode);

}  // namespace mf::translate
