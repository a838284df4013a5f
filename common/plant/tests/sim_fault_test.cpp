#include "common/plant/sim_fault.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mf::plant {
namespace {

TEST(SimFault, ParsesEachFault) {
  SimFault f;
  EXPECT_EQ(parse_sim_fault("occlude on", f), "");
  EXPECT_EQ(f.kind, SimFault::kOcclude);
  EXPECT_TRUE(f.on);
  EXPECT_EQ(parse_sim_fault("block-laser 3 off", f), "");
  EXPECT_EQ(f.kind, SimFault::kBlockLaser);
  EXPECT_EQ(f.head, 2);
  EXPECT_FALSE(f.on);
  EXPECT_EQ(parse_sim_fault("force 5 0 -2", f), "");
  EXPECT_EQ(f.values[0], 5);
  EXPECT_EQ(f.values[2], -2);
  EXPECT_EQ(parse_sim_fault("push 0.1 0 0 0 0 1", f), "");
  EXPECT_EQ(f.values[5], 1);
  EXPECT_EQ(parse_sim_fault("place 0.01 -0.02 0.5", f), "");
  EXPECT_EQ(f.kind, SimFault::kPlace);
}

// Units as ctl goal takes them (a bare number stays SI): the README's push at 0.05 mm/s.
TEST(SimFault, TakesUnitsAsGoalsDo) {
  SimFault f;
  EXPECT_EQ(parse_sim_fault("push 0.05mm/s 0 0 0 0 10deg/s", f), "");
  EXPECT_DOUBLE_EQ(f.values[0], 0.05e-3);
  EXPECT_NEAR(f.values[5], 10 * M_PI / 180, 1e-12);
  EXPECT_EQ(parse_sim_fault("force 200mN 0 -5N 0.1N*m", f), "");
  EXPECT_DOUBLE_EQ(f.values[0], 0.2);
  EXPECT_DOUBLE_EQ(f.values[3], 0.1);
  EXPECT_EQ(parse_sim_fault("place 10mm -20mm 90deg", f), "");
  EXPECT_DOUBLE_EQ(f.values[1], -0.02);
  EXPECT_EQ(parse_sim_fault("push 5mm 0 0", f), "'5mm': push x is a speed (m/s, mm/s)");
}

TEST(SimFault, RefusesWithAReason) {
  SimFault f;
  EXPECT_NE(parse_sim_fault("", f), "");
  EXPECT_NE(parse_sim_fault("occlude maybe", f), "");
  EXPECT_NE(parse_sim_fault("block-laser 9 on", f), "");
  EXPECT_NE(parse_sim_fault("force 1 nan 0", f).find("nan"), std::string::npos);
  EXPECT_NE(parse_sim_fault("force 1000 0 0", f), "");
  EXPECT_NE(parse_sim_fault("push 1", f), "");
  EXPECT_NE(parse_sim_fault("explode", f).find("unknown fault"), std::string::npos);
}

}  // namespace
}  // namespace mf::plant
