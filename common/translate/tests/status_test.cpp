#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/config/loader.hpp"
#include "common/translate/status.hpp"

namespace mf::translate {
namespace {

TEST(StatusTranslation, CoilFeedbackCountsDrivesAndMaxCurrent) {
  mf::msg::CoilFeedback fb;
  fb.section_id(4);
  fb.state(mf::msg::SECTION_FAILSAFE);
  fb.coil_count(3);
  fb.measured_current_a()[0] = 1.5f;
  fb.measured_current_a()[1] = -7.25f;
  fb.measured_current_a()[2] = 2.0f;
  fb.measured_current_a()[3] = 99.0f;  // beyond coil_count: not a coil
  fb.drive_count(2);
  fb.drive_state()[0] = mf::msg::DRIVE_OPERATION_ENABLED;
  fb.drive_state()[1] = mf::msg::DRIVE_FAULT;
  fb.supply_voltage_v(79.0f);
  mf::status::SystemStatus s;
  apply(fb, s);
  ASSERT_EQ(s.sections.count(4), 1u);
  const auto& sec = s.sections.at(4);
  EXPECT_EQ(sec.state, "failsafe");
  EXPECT_EQ(sec.drives, 2);
  EXPECT_EQ(sec.drives_enabled, 1);
  EXPECT_EQ(sec.drives_faulted, 1);
  EXPECT_DOUBLE_EQ(sec.max_abs_current_a, 7.25);
}

TEST(StatusTranslation, NonFinitePoseIsShownInvalid) {
  mf::msg::MoverPose p;
  p.mover_id(2);
  p.valid(true);
  p.source(mf::msg::POSE_SOURCE_CAMERA);
  p.pose_in_global().x_m(std::numeric_limits<double>::quiet_NaN());
  mf::status::SystemStatus s;
  apply(p, s);
  EXPECT_FALSE(s.movers.at(2).pose_valid);
  EXPECT_EQ(s.movers.at(2).pose_source, "camera");
}

TEST(StatusTranslation, ControllerShutoffReasonIsNamed) {
  mf::msg::ControllerStatus c;
  c.mover_id(0);
  c.state(mf::msg::CONTROLLER_SHUT_OFF);
  c.shutoff_reason(mf::msg::SHUTOFF_YAW_ERROR);
  mf::status::SystemStatus s;
  apply(c, s);
  EXPECT_EQ(s.movers.at(0).controller_state, "shut-off");
  EXPECT_EQ(s.movers.at(0).shutoff_reason, "yaw-error");
}

TEST(StatusTranslation, ServicesStaySortedAndUpdateInPlace) {
  mf::msg::ServiceState a;
  a.instance("sim");
  a.state(mf::msg::LIFECYCLE_CONFIGURED);
  mf::msg::ServiceState b;
  b.instance("amplifier/0");
  mf::status::SystemStatus s;
  apply(a, s);
  apply(b, s);
  a.state(mf::msg::LIFECYCLE_ACTIVE);
  apply(a, s);
  ASSERT_EQ(s.services.size(), 2u);
  EXPECT_EQ(s.services[0].instance, "amplifier/0");
  EXPECT_EQ(s.services[1].state, "active");
  remove_service("sim", s);
  EXPECT_EQ(s.services.size(), 1u);
}

TEST(StatusTranslation, InstallationInfoCountsCoils) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  const auto msg = to_installation_info(inst, 9, 5);
  EXPECT_EQ(msg.coil_count(), 768);
  EXPECT_EQ(msg.section_count(), 8);
  EXPECT_EQ(msg.domain_id(), 9u);
  mf::status::SystemStatus s;
  apply(msg, s);
  EXPECT_EQ(s.installation->name, "magfloor-camera");
}

}  // namespace
}  // namespace mf::translate
