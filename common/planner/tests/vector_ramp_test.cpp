#include <gtest/gtest.h>

#include <cmath>

#include "common/planner/vector_ramp.hpp"

namespace mf::planner {
namespace {

using Ramp2 = VectorRamp<2>;

struct RampRun {
  int steps = 0;
  double max_speed = 0;
  double max_dv = 0;
  Ramp2::Step last{};
};

// Steps until arrival (or a cap), recording the largest speed and velocity change per step.
RampRun run(Ramp2& ramp, int cap, int change_at = -1, Eigen::Vector2d new_goal = {}) {
  RampRun r;
  Eigen::Vector2d v_prev = ramp.velocity();
  for (int i = 0; i < cap; ++i) {
    if (i == change_at) ramp.set_goal(new_goal);
    r.last = ramp.step();
    ++r.steps;
    r.max_speed = std::max(r.max_speed, r.last.velocity.norm());
    r.max_dv = std::max(r.max_dv, (r.last.velocity - v_prev).norm());
    v_prev = r.last.velocity;
    if (r.last.arrived) break;
  }
  return r;
}

TEST(VectorRamp, NeverFasterThanVmaxNorHarderThanAAndEndsExactlyOnTheGoal) {
  const double v_max = 0.5, a = 2.5, ts = 0.001;
  Ramp2 ramp;
  ramp.set_limits(v_max, a, ts);
  ramp.reset({0.0, 0.0});
  const Eigen::Vector2d goal(0.3, -0.2);
  ramp.set_goal(goal);
  const RampRun r = run(ramp, 100000);
  ASSERT_TRUE(r.last.arrived);
  EXPECT_EQ(r.last.position, goal);  // exactly, not approximately
  EXPECT_LE(r.max_speed, v_max * (1 + 1e-12));
  EXPECT_LE(r.max_dv, a * ts * (1 + 1e-9));
  // Trapezoid: distance / v_max + v_max / a, plus a few steps of discretisation.
  const double expected = goal.norm() / v_max + v_max / a;
  EXPECT_NEAR(r.steps * ts, expected, 0.02);
}

TEST(VectorRamp, VelocityPointsAtTheGoalWhileCruising) {
  Ramp2 ramp;
  ramp.set_limits(0.3, 2.5, 0.001);
  ramp.reset({0.1, 0.1});
  ramp.set_goal({-0.2, 0.5});
  for (int i = 0; i < 700; ++i) ramp.step();
  const Eigen::Vector2d dir = (ramp.goal() - ramp.position()).normalized();
  EXPECT_NEAR(ramp.velocity().normalized().dot(dir), 1.0, 1e-9);
  EXPECT_NEAR(ramp.velocity().norm(), 0.3, 1e-12);
}

TEST(VectorRamp, AGoalChangedMidRampBendsTheVelocityWithoutAJump) {
  // Fig. A.1: first to (1030, -345) mm, then, halfway, to (1030, 345) mm; 500 mm/s and 500 mm/s^2.
  const double a = 0.5, ts = 0.001;
  Ramp2 ramp;
  ramp.set_limits(0.5, a, ts);
  ramp.reset({0.0, -0.345});
  ramp.set_goal({1.030, -0.345});
  const RampRun r = run(ramp, 100000, 1500, {1.030, 0.345});
  ASSERT_TRUE(r.last.arrived);
  EXPECT_EQ(r.last.position, Eigen::Vector2d(1.030, 0.345));
  EXPECT_LE(r.max_dv, a * ts * (1 + 1e-9));
  EXPECT_LE(r.max_speed, 0.5 * (1 + 1e-12));
}

TEST(VectorRamp, ShortMoveNeverReachesVmaxButStillLandsOnTheGoal) {
  Ramp2 ramp;
  ramp.set_limits(0.5, 2.5, 0.001);
  ramp.reset({0.0, 0.0});
  ramp.set_goal({0.004, 0.003});
  const RampRun r = run(ramp, 10000);
  ASSERT_TRUE(r.last.arrived);
  EXPECT_EQ(r.last.position, Eigen::Vector2d(0.004, 0.003));
  EXPECT_LT(r.max_speed, 0.5 * 0.5);
  EXPECT_LE(r.max_dv, 2.5 * 0.001 * (1 + 1e-9));
}

// A stop or a goal that puts the goal exactly where the ramp is while it moves at 1-2 steps' worth of acceleration
// (a ts < |v| <= 2 a ts): eq. A.4's direction is 0/0 there, and the reference went NaN (found: a goal refused as
// "not a finite number" after a stop, in a fresh clone's planner_service_test beside a busy process).
TEST(VectorRamp, OnItsGoalWhileStillMovingItStaysFiniteAndComesBackToRest) {
  Ramp2 r;
  r.set_limits(0.3, 2.5, 0.001);
  const Ramp2::Vec here(0.01, 0.02);
  r.reset(here, Ramp2::Vec(0.0037, 0));
  r.set_goal(here);
  bool arrived = false;
  for (int i = 0; i < 1000 && !arrived; ++i) {
    const auto s = r.step();
    ASSERT_TRUE(s.position.allFinite() && s.velocity.allFinite()) << "step " << i;
    arrived = s.arrived;
  }
  EXPECT_TRUE(arrived);
  EXPECT_NEAR((r.position() - here).norm(), 0, 1e-12);
}

TEST(VectorRamp, SingleAxisTurnsYawTwiceRound) {
  VectorRamp<1> yaw;
  const double w = 75 * M_PI / 180, a = 200 * M_PI / 180, ts = 0.001;  // §6.4: 75 deg/s, 200 deg/s^2
  yaw.set_limits(w, a, ts);
  yaw.reset(Eigen::Matrix<double, 1, 1>(0.0));
  yaw.set_goal(Eigen::Matrix<double, 1, 1>(4 * M_PI));  // 720 degrees
  VectorRamp<1>::Step s{};
  int steps = 0;
  double max_rate = 0;
  while (!(s = yaw.step()).arrived && steps < 100000) {
    ++steps;
    max_rate = std::max(max_rate, std::abs(s.velocity[0]));
  }
  EXPECT_EQ(s.position[0], 4 * M_PI);
  EXPECT_NEAR(max_rate, w, 1e-12);
  EXPECT_NEAR(steps * ts, 4 * M_PI / w + w / a, 0.02);
}

}  // namespace
}  // namespace mf::planner
