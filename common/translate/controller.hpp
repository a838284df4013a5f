#pragma once
// The controller core's inputs and outputs <-> mf/pose, mf/reference, mf/coil_feedback, mf/coil_targets and
// mf/controller/status.
#include <string>

#include "coils.h"
#include "common/control/controller.hpp"
#include "controller.h"
#include "pose.h"
#include "reference.h"

namespace mf::translate {

void pose_input(const mf::msg::MoverPose& msg, mf::control::ControllerInputs& in);
void reference_input(const mf::msg::Reference& msg, mf::control::ControllerInputs& in);
mf::control::SectionReport section_report(const mf::msg::CoilFeedback& msg);
// The targets of one section (its coils that are active carry their current, the rest 0 A).
void to_coil_targets(const mf::control::ControllerOutputs& out, const mf::control::SectionCommand& section, int coil_count,
                     uint16_t mover_id, int64_t pose_measured_ns, int64_t now_ns, mf::msg::CoilTargets& msg);
struct CycleTiming {
  int64_t pose_measured_ns = 0;
  uint32_t cycle_time_ns = 0;
  uint32_t overruns = 0;
};
void to_controller_status(const mf::control::ControllerOutputs& out, uint16_t mover_id, bool estimator_enabled,
                          const CycleTiming& timing, int64_t now_ns, mf::msg::ControllerStatus& msg);

// The controller's state as mf/controller/state carries it (written when it changes).
struct ControllerStateView {
  mf::control::ControllerState state = mf::control::ControllerState::kIdle;
  mf::control::Shutoff shutoff = mf::control::Shutoff::kNone;
  int shutoff_section = -1;
  bool levitating = false;
  bool operator==(const ControllerStateView&) const = default;
};
ControllerStateView controller_state_view(const mf::control::ControllerOutputs& out, bool levitating);
void to_controller_state(const ControllerStateView& view, uint16_t mover_id, int64_t measured_ns, int64_t now_ns,
                         mf::msg::ControllerState& msg);
ControllerStateView from_controller_state(const mf::msg::ControllerState& msg);
// The view in one word, so that threads hand it over with a plain atomic store and load.
uint64_t pack(const ControllerStateView& view);
ControllerStateView unpack(uint64_t word);
// Why the mover does not levitate, in words an operator acts on ("" when it does): for refusing motion.
std::string not_levitating_reason(const ControllerStateView& view);

}  // namespace mf::translate
