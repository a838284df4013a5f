#include "common/translate/planner.hpp"

#include <fmt/format.h>

#include "common/translate/axes.hpp"
#include "common/translate/text.hpp"

namespace mf::translate {

void pose_input(const mf::msg::MoverPose& msg, mf::planner::PlannerInputs& in) {
  const mf::planner::Vector6 v = pose6(msg.pose_in_global());
  if (!msg.valid() || !v.allFinite()) return;
  in.measured = v;
  in.pose_valid = true;
}

void to_reference(const mf::planner::PlannerOutput& out, int64_t now_ns, mf::msg::Reference& msg) {
  msg.stamp().measured_ns(now_ns);
  msg.stamp().published_ns(now_ns);
  msg.step(out.step);
  set_pose6(msg.position_in_global(), out.position);
  set_axis6(msg.velocity_in_global(), out.velocity);
  set_axis6(msg.feedforward_in_global(), out.feedforward);
  msg.log_run(out.log_run);
  msg.run_id(out.run_id);
}

uint8_t planner_mode_code(mf::planner::Mode mode) {
  switch (mode) {
    case mf::planner::Mode::kIdle: return mf::msg::PLANNER_IDLE;
    case mf::planner::Mode::kMoving: return mf::msg::PLANNER_MOVING;
    case mf::planner::Mode::kShape: return mf::msg::PLANNER_SHAPE;
    case mf::planner::Mode::kApproach: return mf::msg::PLANNER_APPROACH;
    case mf::planner::Mode::kPlaying:
    case mf::planner::Mode::kLearning: return mf::msg::PLANNER_PLAYING;
  }
  return mf::msg::PLANNER_IDLE;
}

void to_planner_state(uint16_t mover_id, const mf::planner::PlannerOutput& out, int iteration, int total,
                      const std::optional<mf::planner::IlcSummary>& last, int64_t now_ns, mf::msg::PlannerState& msg) {
  msg.mover_id(mover_id);
  msg.stamp().measured_ns(now_ns);
  msg.stamp().published_ns(now_ns);
  msg.mode(planner_mode_code(out.mode));
  msg.run_id(out.run_id);
  msg.log_run(out.log_run);
  msg.iteration(static_cast<uint32_t>(iteration));
  msg.iterations_total(static_cast<uint32_t>(total));
  for (int a = 0; a < 6; ++a) msg.last_mean_abs_error()[a] = last ? last->mean_abs_error[a] : 0.0;
  std::string detail = mf::planner::mode_name(out.mode);
  if (total > 0) detail += fmt::format(", learning run {} of {}", iteration, total);
  if (last)
    detail += fmt::format("; run {} mean |error| x {:.3f} mm y {:.3f} mm z {:.3f} mm", last->run,
                          last->mean_abs_error[0] * 1e3, last->mean_abs_error[1] * 1e3, last->mean_abs_error[2] * 1e3);
  msg.detail(bounded(detail, 160));
}

}  // namespace mf::translate
