#include "common/translate/controller.hpp"

#include "common/translate/axes.hpp"

namespace mf::translate {

void pose_input(const mf::msg::MoverPose& msg, mf::control::ControllerInputs& in) {
  in.pose_valid = msg.valid();
  // The controller counts frames itself (§3.4.2 (1)); the fusion's stale flag is for operators and its fallback.
  in.pose_stale = false;
  in.frame = msg.frame_number();
  in.pose = pose6(msg.pose_in_global());  // the core stops a non-finite pose at its boundary
}

void reference_input(const mf::msg::Reference& msg, mf::control::ControllerInputs& in) {
  in.reference_valid = true;
  in.reference = pose6(msg.position_in_global());
  in.reference_velocity = axis6(msg.velocity_in_global());
  in.feedforward = axis6(msg.feedforward_in_global());
}

mf::control::SectionReport section_report(const mf::msg::CoilFeedback& msg) {
  switch (msg.state()) {
    case mf::msg::SECTION_IDLE: return mf::control::SectionReport::kIdle;
    case mf::msg::SECTION_ACTIVE: return mf::control::SectionReport::kActive;
    case mf::msg::SECTION_FAILSAFE: return mf::control::SectionReport::kFailsafe;
    case mf::msg::SECTION_FAULT: return mf::control::SectionReport::kFault;
    case mf::msg::SECTION_SELF_TEST: return mf::control::SectionReport::kSelfTest;
    default: return mf::control::SectionReport::kUnknown;
  }
}

void to_coil_targets(const mf::control::ControllerOutputs& out, const mf::control::SectionCommand& section, int coil_count,
                     uint16_t mover_id, int64_t pose_measured_ns, int64_t now_ns, mf::msg::CoilTargets& msg) {
  msg.section_id(static_cast<uint16_t>(section.section_id));
  msg.mover_id(mover_id);
  msg.cycle(out.cycle);
  msg.enable(section.enable);
  msg.coil_count(static_cast<uint16_t>(coil_count));
  msg.stamp().measured_ns(pose_measured_ns);
  msg.stamp().published_ns(now_ns);
  auto& current = msg.current_a();
  current.fill(0.0f);
  if (!section.enable) return;
  for (int i = 0; i < out.active.count; ++i) {
    const int index = out.active.coil_index[i];
    if (out.active.section_id[i] == section.section_id && index >= 0 && index < coil_count)
      current[index] = static_cast<float>(out.allocation.current_a[i]);
  }
}

void to_controller_status(const mf::control::ControllerOutputs& out, uint16_t mover_id, bool estimator_enabled,
                          const CycleTiming& t, int64_t now_ns, mf::msg::ControllerStatus& msg) {
  msg.mover_id(mover_id);
  msg.stamp().measured_ns(t.pose_measured_ns);
  msg.stamp().published_ns(now_ns);
  msg.cycle(out.cycle);
  msg.state(static_cast<uint8_t>(out.state));
  msg.shutoff_reason(static_cast<uint8_t>(out.shutoff));
  msg.shutoff_section(static_cast<int16_t>(out.shutoff_section));
  set_pose6(msg.error_in_global(), out.error);
  set_axis6(msg.effort_p_in_global(), out.effort_p);
  set_axis6(msg.effort_i_in_global(), out.effort_i);
  set_axis6(msg.effort_d_in_global(), out.effort_d);
  set_axis6(msg.effort_ff_in_global(), out.effort_ff);
  set_axis6(msg.wrench_in_mover(), out.wrench_in_mover);
  msg.max_abs_current_a(static_cast<float>(out.max_abs_current_a));
  msg.active_coils(static_cast<uint16_t>(out.active.count));
  msg.saturated_coils(static_cast<uint16_t>(out.allocation.saturated));
  msg.coil_power_w(static_cast<float>(out.coil_power_w));
  msg.cycle_time_ns(t.cycle_time_ns);
  msg.overruns(t.overruns);
  msg.estimator_enabled(estimator_enabled);
}

ControllerStateView controller_state_view(const mf::control::ControllerOutputs& out, bool levitating) {
  return {out.state, out.state == mf::control::ControllerState::kShutOff ? out.shutoff : mf::control::Shutoff::kNone,
          out.state == mf::control::ControllerState::kShutOff ? out.shutoff_section : -1, levitating};
}

void to_controller_state(const ControllerStateView& view, uint16_t mover_id, int64_t measured_ns, int64_t now_ns,
                         mf::msg::ControllerState& msg) {
  msg.mover_id(mover_id);
  msg.stamp().measured_ns(measured_ns);
  msg.stamp().published_ns(now_ns);
  msg.state(static_cast<uint8_t>(view.state));
  msg.shutoff_reason(static_cast<uint8_t>(view.shutoff));
  msg.shutoff_section(static_cast<int16_t>(view.shutoff_section));
  msg.levitating(view.levitating);
}

ControllerStateView from_controller_state(const mf::msg::ControllerState& msg) {
  return {static_cast<mf::control::ControllerState>(msg.state()), static_cast<mf::control::Shutoff>(msg.shutoff_reason()),
          msg.shutoff_section(), msg.levitating()};
}

uint64_t pack(const ControllerStateView& v) {
  return static_cast<uint64_t>(v.state) | static_cast<uint64_t>(v.shutoff) << 8 |
         static_cast<uint64_t>(static_cast<uint16_t>(v.shutoff_section)) << 16 | static_cast<uint64_t>(v.levitating) << 32;
}

ControllerStateView unpack(uint64_t w) {
  return {static_cast<mf::control::ControllerState>(w & 0xff), static_cast<mf::control::Shutoff>((w >> 8) & 0xff),
          static_cast<int16_t>(static_cast<uint16_t>((w >> 16) & 0xffff)), ((w >> 32) & 1) != 0};
}

std::string not_levitating_reason(const ControllerStateView& v) {
  using S = mf::control::ControllerState;
  if (v.levitating) return "";
  switch (v.state) {
    case S::kIdle: return "the mover is not levitating: its drives are off (ctl enable)";
    case S::kDrivesEnabled: return "the mover is not levitating: drives on, control off (ctl enable)";
    case S::kActive: return "the mover is not levitating yet: it is lifting off or settling";
    case S::kShutOff: {
      std::string why = std::string("the mover is not levitating: its controller shut off (") +
                        mf::control::shutoff_name(v.shutoff);
      if (mf::control::shutoff_names_section(v.shutoff)) why += ", section " + std::to_string(v.shutoff_section);
      return why + "); ctl reset, then ctl enable";
    }
  }
  return "the mover is not levitating";
}

}  // namespace mf::translate
