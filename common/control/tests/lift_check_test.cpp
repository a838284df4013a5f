#include "common/control/lift_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/control/from_config.hpp"
#include "common/control/tests/test_support.hpp"

namespace mf::control {
namespace {

constexpr double kDeg = M_PI / 180;

class LiftCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    inst_ = testing::installation("prototype64-camera");
    map_ = mf::stator::CoilMap::from_config(inst_.stator());
    check_.configure(controller_settings(inst_), lift_check_settings(inst_), &testing::harmonic_model(), &map_);
  }
  static Vector6 pose(double x_m, double y_m, double yaw_rad) {
    Vector6 p;
    p << x_m, y_m, 0.006, 0, 0, yaw_rad;
    return p;
  }
  mf::config::Installation inst_;
  mf::stator::CoilMap map_;
  LiftCheck check_;
};

// Where the mover rests after start-up it is held with room: well inside the 9 A limit and the supply's 30 A.
TEST_F(LiftCheckTest, TheStartPoseHoldsWellInsideTheLimits) {
  const auto v = check_.at(pose(0, 0, 0));
  EXPECT_TRUE(v.ok) << v.why;
  EXPECT_GT(v.max_current_a, 0.5);
  EXPECT_LT(v.max_current_a, 6);
  EXPECT_LT(v.supply_current_a, 24);
}

// The README's old example, a quarter turn at x = 10 mm on the 64 coils, tripped the supply at about 42 deg: the
// check finds a pose on that path that fails, names it, and finds a site nearby where the same turn holds.
TEST_F(LiftCheckTest, AQuarterTurnAtTenMillimetresFailsOnItsWayAndANearbySiteIsFound) {
  for (int deg = 0; deg <= 90; deg += 15) {
    const auto v = check_.at(pose(0.010, 0, deg * kDeg));
    std::printf("x 10 mm yaw %2d deg: max %.2f A, supply %.1f A %s\n", deg, v.max_current_a, v.supply_current_a,
                v.ok ? "" : v.why.c_str());
  }
  const auto v = check_.along(pose(0.010, 0, 0), pose(0.010, 0, 90 * kDeg));
  ASSERT_FALSE(v.ok) << "max " << v.max_current_a << " A, supply " << v.supply_current_a << " A";
  EXPECT_GT(v.pose[kGamma], 10 * kDeg);
  EXPECT_LT(v.pose[kGamma], 80 * kDeg);
  EXPECT_FALSE(v.why.empty());
  const auto site = check_.nearest_site(pose(0.010, 0, 0), pose(0.010, 0, 90 * kDeg), 0.04);
  ASSERT_TRUE(site.has_value());
  std::printf("nearest site for the quarter turn: x %.1f mm, y %.1f mm\n", (*site)[0] * 1e3, (*site)[1] * 1e3);
  EXPECT_TRUE(check_.along(pose((*site)[0], (*site)[1], 0), pose((*site)[0], (*site)[1], 90 * kDeg)).ok);
  const std::string why = check_.refusal(pose(0.010, 0, 0), pose(0.010, 0, 90 * kDeg));
  EXPECT_NE(why.find("the coils cannot hold the mover on the way: at x 10.0 mm"), std::string::npos) << why;
  EXPECT_NE(why.find("the same turn holds at x"), std::string::npos) << why;
}

// §6.4 on the 64 coils: with the mover's centre between two coils (over a coil column in x, between two rows in y)
// a full turn holds (Fig. 6.15); at x = y = -38 mm, between four, "infinite rotation is not possible ... due to force
// and torque" (Fig. 6.13's site).
TEST_F(LiftCheckTest, AFullTurnHoldsBetweenTwoCoilsAndNotBetweenFour) {
  const double half_pitch = 0.0762 / 2;
  const auto two = check_.along(pose(half_pitch, 0, -M_PI), pose(half_pitch, 0, M_PI));
  EXPECT_TRUE(two.ok) << two.why << " at yaw " << two.pose[kGamma] / kDeg << " deg";
  const auto four = check_.along(pose(-half_pitch, -half_pitch, -M_PI), pose(-half_pitch, -half_pitch, M_PI));
  EXPECT_FALSE(four.ok) << "a full turn between four coils should not hold";
}

TEST_F(LiftCheckTest, AStraightMoveWithoutTurningHolds) {
  const auto v = check_.along(pose(0, 0, 0), pose(0.05, -0.03, 0));
  EXPECT_TRUE(v.ok) << v.why << " at x " << v.pose[kX] * 1e3 << " mm";
}

// A shape keeps the yaw it starts with. At 40 deg the mover holds at (-40, 0) mm and at the circle's other three
// quarter points, and not on the diagonals between: a circle of 40 mm about the origin from there is refused
// where it first fails, and the same circle at yaw 0 holds all around.
TEST_F(LiftCheckTest, ACircleIsCheckedAllAroundAtTheYawItKeeps) {
  const auto circle = [&](double yaw_rad) {
    std::vector<Vector6> poses;
    for (int k = 0; k <= 360; ++k)  // 0.7 mm apart: passed over to one a 2 mm step
      poses.push_back(pose(-0.04 * std::cos(k * kDeg), -0.04 * std::sin(k * kDeg), yaw_rad));
    return poses;
  };
  ASSERT_TRUE(check_.at(pose(-0.04, 0, 40 * kDeg)).ok) << "where it starts, it holds";
  const auto tilted = circle(40 * kDeg), aligned = circle(0);
  const auto v = check_.through(tilted.front(), tilted);
  ASSERT_FALSE(v.ok);
  EXPECT_LT(v.pose[kY], 0) << "it runs clockwise from its left point: down first";
  EXPECT_GT(v.pose[kX], -0.04);
  const std::string why = check_.path_refusal(tilted.front(), tilted, "this circle");
  EXPECT_NE(why.find("the coils cannot hold the mover on this circle: at x "), std::string::npos) << why;
  EXPECT_NE(why.find("yaw 40.0 deg"), std::string::npos) << why;
  EXPECT_EQ(check_.path_refusal(aligned.front(), aligned, "this circle"), "");
}

// The same for a shape as for a goal's turn: at 40 deg of yaw a small circle on the diagonal (-28, -28) mm cannot
// be held; the nearest shift that holds it all along is found within 40 mm, and the circle moved by it holds.
TEST_F(LiftCheckTest, AShapeThatCannotBeHeldGetsTheNearestShiftWhereItHolds) {
  std::vector<Vector6> circle;
  for (int k = 0; k <= 360; k += 5)
    circle.push_back(pose(-0.028 - 0.005 * std::cos(k * kDeg), -0.028 - 0.005 * std::sin(k * kDeg), 40 * kDeg));
  ASSERT_FALSE(check_.through(circle.front(), circle).ok) << "on the diagonal at 40 deg it should not hold";
  const auto d = check_.nearest_shift(0.04, [&](const Eigen::Vector2d& shift) {
    std::vector<Vector6> moved = circle;
    for (auto& p : moved) p.head<2>() += shift;
    return moved;
  });
  ASSERT_TRUE(d.has_value());
  std::printf("shift: %.1f mm, %.1f mm\n", (*d)[0] * 1e3, (*d)[1] * 1e3);
  EXPECT_GT(d->norm(), 0.004);
  EXPECT_LE(d->norm(), 0.04 + 1e-9);
  std::vector<Vector6> moved = circle;
  for (auto& p : moved) p.head<2>() += *d;
  EXPECT_TRUE(check_.through(moved.front(), moved).ok);
  // None nearer: every grid shift shorter than it fails somewhere.
  for (double dx = -0.04; dx <= 0.04; dx += 0.005)
    for (double dy = -0.04; dy <= 0.04; dy += 0.005) {
      if (std::hypot(dx, dy) >= d->norm() - 1e-9) continue;
      std::vector<Vector6> nearer = circle;
      for (auto& p : nearer) p.head<2>() += Eigen::Vector2d(dx, dy);
      EXPECT_FALSE(check_.through(nearer.front(), nearer).ok) << dx << " " << dy;
    }
}

// A trajectory file's steps, 1 ms apart, turning a quarter at x = 10 mm at 75 deg/s: the same verdict as the
// straight turn, the path's sparse steps (a jump between two rows) sampled in between.
TEST_F(LiftCheckTest, ATrajectorysStepsAreCheckedDenseOrSparse) {
  std::vector<Vector6> dense;
  for (int k = 0; k <= 1200; ++k) dense.push_back(pose(0.010, 0, 75 * kDeg * k * 1e-3));
  const auto v = check_.through(dense.front(), dense);
  ASSERT_FALSE(v.ok);
  const auto straight = check_.along(pose(0.010, 0, 0), pose(0.010, 0, 90 * kDeg));
  EXPECT_NEAR(v.pose[kGamma], straight.pose[kGamma], 1.01 * kDeg);
  const auto sparse = check_.through(pose(0.010, 0, 0), {pose(0.010, 0, 90 * kDeg)});
  EXPECT_FALSE(sparse.ok);
  EXPECT_NEAR(sparse.pose[kGamma], straight.pose[kGamma], 1e-9);
  EXPECT_TRUE(check_.through(pose(0, 0, 0), {pose(0.05, -0.03, 0)}).ok);
}

}  // namespace
}  // namespace mf::control
