#include <gtest/gtest.h>

#include <cmath>

#include "common/planner/shape_path.hpp"

namespace mf::planner {
namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// The largest distance from any 1 ms reference of the run the planner makes of `r` to the waypoints' polyline.
double worst_miss(const ShapeRequest& r, const std::vector<Vector6>& waypoints, const Vector6& start) {
  PlannerConfig config;
  config.travel_x_m = config.travel_y_m = 0.120;
  Planner planner;
  planner.configure(config);
  planner.reset(start);
  EXPECT_TRUE(planner.shape(r, false).accepted);
  double worst = 0;
  for (int n = 0; n < 200000 && !(n > 0 && planner.mode() == Mode::kIdle); ++n) {
    const Vector6 p = planner.update({}).position;
    double nearest = 1e9;
    for (size_t i = 1; i < waypoints.size(); ++i)
      nearest = std::min(nearest, distance_to_segment(p.head<2>(), waypoints[i - 1].head<2>(), waypoints[i].head<2>()));
    worst = std::max(worst, nearest);
    EXPECT_EQ(p.tail<4>(), start.tail<4>()) << "a shape moves x and y only";
  }
  return worst;
}

Vector6 pose(double x, double y, double yaw) {
  Vector6 p;
  p << x, y, 0.006, 0, 0, yaw;
  return p;
}

ShapeRequest circle_about(double radius_m, const Eigen::Vector2d& centre_m) {
  ShapeRequest r;
  r.kind = ShapeRequest::kCircle;
  r.radius_x_m = r.radius_y_m = radius_m;
  r.centred = true;
  r.centre_m = centre_m;
  return r;
}

TEST(ShapeWaypoints, ACentredCircleIsApproachedAndGoneAroundWhereThePlannerRunsIt) {
  ShapeRequest r = circle_about(0.05, {0.02, -0.01});
  r.loops = 2;
  const Vector6 start = pose(0.01, 0.03, 0.2);
  const auto w = shape_waypoints(r, start, 0.002);
  ASSERT_GT(w.size(), 100u);
  EXPECT_EQ(w.front(), start);
  EXPECT_TRUE(w[1].head<2>().isApprox(Eigen::Vector2d(-0.03, -0.01))) << "its left point";
  for (size_t i = 2; i < w.size(); ++i) EXPECT_LE((w[i] - w[i - 1]).head<2>().norm(), 0.002 + 1e-12);
  EXPECT_LT(worst_miss(r, w, start), 1e-4) << "chords 2 mm long on a 50 mm radius miss the arc by 10 um";
}

// A refusal's suggestion moves a centred shape but still approaches it from here; a shape from here moves with its
// start.
TEST(ShapeWaypoints, AShiftedShapeIsTheSameShapeMovedWithOrWithoutItsStart) {
  ShapeRequest r = circle_about(0.02, {0.02, -0.01});
  const Vector6 start = pose(0.01, 0.03, 0.2);
  const Eigen::Vector2d shift(-0.01, 0.025);
  const auto plain = shape_waypoints(r, start, 0.002), moved = shifted_shape_waypoints(r, start, shift, 0.002);
  ASSERT_EQ(moved.size(), plain.size());
  EXPECT_EQ(moved.front(), start) << "a centred shape is approached from where the mover is";
  for (size_t i = 1; i < moved.size(); ++i) EXPECT_TRUE(moved[i].head<2>().isApprox(plain[i].head<2>() + shift)) << i;
  r.centred = false;
  const auto here = shape_waypoints(r, start, 0.002), here_moved = shifted_shape_waypoints(r, start, shift, 0.002);
  ASSERT_EQ(here_moved.size(), here.size());
  for (size_t i = 0; i < here.size(); ++i) {
    EXPECT_TRUE(here_moved[i].head<2>().isApprox(here[i].head<2>() + shift)) << i;
    EXPECT_EQ(here_moved[i].tail<4>(), here[i].tail<4>());
  }
}

TEST(ShapeWaypoints, ARectangleFromHereIsItsCorners) {
  ShapeRequest r;
  r.kind = ShapeRequest::kRectangle;
  r.width_m = 0.04;
  r.height_m = -0.03;
  const Vector6 start = pose(-0.02, 0.01, 0);
  const auto w = shape_waypoints(r, start, 0.002);
  ASSERT_EQ(w.size(), 6u);
  EXPECT_TRUE(w[3].head<2>().isApprox(Eigen::Vector2d(0.02, -0.02)));
  EXPECT_LT(worst_miss(r, w, start), 1e-9);
}

TEST(ShapeWaypoints, AFigureEightIsSampledAlongItsWholePath) {
  ShapeRequest r;
  r.kind = ShapeRequest::kFigureEight;
  r.radius_x_m = 0.04;
  r.radius_y_m = 0.02;
  const Vector6 start = pose(-0.04, 0, 0);
  const auto w = shape_waypoints(r, start, 0.002);
  EXPECT_LT(worst_miss(r, w, start), 1e-4);
}

TEST(ShapeWaypoints, AShapeThePlannerRefusesHasNone) {
  ShapeRequest r;
  r.radius_x_m = 0;
  EXPECT_TRUE(shape_waypoints(r, pose(0, 0, 0), 0.002).empty());
  r.radius_x_m = 0.05;
  r.speed_m_per_s = 0;
  EXPECT_TRUE(shape_waypoints(r, pose(0, 0, 0), 0.002).empty());
}

}  // namespace
}  // namespace mf::planner
