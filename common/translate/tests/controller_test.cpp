#include "common/translate/controller.hpp"

#include <gtest/gtest.h>

namespace mf::translate {
namespace {

TEST(TranslateController, TargetsCarryOnlyThisSectionsActiveCoils) {
  mf::control::ControllerOutputs out;
  out.cycle = 42;
  out.active.count = 3;
  out.active.section_id = {0, 1, 0};
  out.active.coil_index = {5, 7, 63};
  out.allocation.current_a.setZero();
  out.allocation.current_a[0] = 1.5;
  out.allocation.current_a[1] = -2.0;
  out.allocation.current_a[2] = 3.0;
  mf::control::SectionCommand s{0, true, true};
  mf::msg::CoilTargets m;
  to_coil_targets(out, s, 64, 1, 100, 200, m);
  EXPECT_EQ(m.section_id(), 0);
  EXPECT_EQ(m.cycle(), 42u);
  EXPECT_TRUE(m.enable());
  EXPECT_FLOAT_EQ(m.current_a()[5], 1.5f);
  EXPECT_FLOAT_EQ(m.current_a()[63], 3.0f);
  EXPECT_FLOAT_EQ(m.current_a()[7], 0.0f);  // section 1's coil
  s.enable = false;  // a release: 0 A everywhere
  to_coil_targets(out, s, 64, 1, 100, 200, m);
  EXPECT_FALSE(m.enable());
  EXPECT_FLOAT_EQ(m.current_a()[5], 0.0f);
}

TEST(TranslateController, PoseAndReferenceInputs) {
  mf::msg::MoverPose p;
  p.valid(true);
  p.frame_number(9);
  p.pose_in_global().z_m(0.006);
  mf::control::ControllerInputs in;
  pose_input(p, in);
  EXPECT_TRUE(in.pose_valid);
  EXPECT_EQ(in.frame, 9u);
  EXPECT_EQ(in.pose[2], 0.006);
  mf::msg::Reference r;
  r.position_in_global().x_m(0.01);
  r.feedforward_in_global().z(3);
  reference_input(r, in);
  EXPECT_TRUE(in.reference_valid);
  EXPECT_EQ(in.reference[0], 0.01);
  EXPECT_EQ(in.feedforward[2], 3);
  mf::msg::CoilFeedback fb;
  fb.state(mf::msg::SECTION_FAILSAFE);
  EXPECT_EQ(section_report(fb), mf::control::SectionReport::kFailsafe);
}

TEST(TranslateController, StateRoundTripsAndNamesTheShutoffOnlyWhenShutOff) {
  mf::control::ControllerOutputs out;
  out.state = mf::control::ControllerState::kActive;
  out.shutoff = mf::control::Shutoff::kPoseStale;  // a stale reason from before a reset: not the state's
  out.shutoff_section = 2;
  auto view = controller_state_view(out, true);
  EXPECT_EQ(view.shutoff, mf::control::Shutoff::kNone);
  EXPECT_EQ(view.shutoff_section, -1);
  out.state = mf::control::ControllerState::kShutOff;
  out.shutoff = mf::control::Shutoff::kSectionFault;
  view = controller_state_view(out, false);
  mf::msg::ControllerState m;
  to_controller_state(view, 3, 10, 20, m);
  EXPECT_EQ(m.mover_id(), 3);
  EXPECT_EQ(m.state(), mf::msg::CONTROLLER_SHUT_OFF);
  EXPECT_EQ(m.shutoff_reason(), mf::msg::SHUTOFF_SECTION_FAULT);
  EXPECT_EQ(m.shutoff_section(), 2);
  EXPECT_EQ(from_controller_state(m), view);
  EXPECT_EQ(unpack(pack(view)), view);
  EXPECT_EQ(not_levitating_reason(view),
            "the mover is not levitating: its controller shut off (a stator section under the mover faulted or went "
            "fail-safe, section 2); ctl reset, then ctl enable");
  EXPECT_EQ(not_levitating_reason({mf::control::ControllerState::kActive, mf::control::Shutoff::kNone, -1, true}), "");
  EXPECT_EQ(unpack(pack(ControllerStateView{})).shutoff_section, -1);
}

}  // namespace
}  // namespace mf::translate
