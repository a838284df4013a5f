#include "common/translate/enum_legend.hpp"

#include <gtest/gtest.h>

namespace mf::translate {
namespace {

TEST(EnumLegend, NamesEveryValueOfTheContractsEnumeratedFields) {
  EXPECT_EQ(enum_legend("mf/coil_feedback", "state"), "0 idle; 1 active; 2 failsafe; 3 fault; 4 self-test");
  EXPECT_EQ(enum_legend("mf/coil_feedback", "drive_state[12]"),
            "0 not-ready; 1 switch-on-disabled; 2 ready-to-switch-on; 3 switched-on; 4 operation-enabled; 5 fault; "
            "6 offline");
  EXPECT_EQ(enum_legend("mf/controller/status", "state"), "0 idle; 1 drives-enabled; 2 active; 3 shut-off");
  const std::string shutoff = enum_legend("mf/controller/state", "shutoff_reason");
  EXPECT_EQ(shutoff.rfind("0 none; 1 pose-stale; 2 xy-error", 0), 0u) << shutoff;
  EXPECT_NE(shutoff.find("11 section-not-driving"), std::string::npos) << shutoff;
  EXPECT_EQ(enum_legend("mf/pose", "source"), "0 none; 1 camera; 2 laser");
  EXPECT_EQ(enum_legend("mf/planner/state", "mode"), "0 idle; 1 moving; 2 shape; 3 approach; 4 playing");
  EXPECT_EQ(enum_legend("mf/pose", "pose_in_global.z_m"), "");
  EXPECT_EQ(enum_legend("mf/sim/truth", "state"), "");
}

}  // namespace
}  // namespace mf::translate
