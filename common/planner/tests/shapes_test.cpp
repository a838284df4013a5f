#include <gtest/gtest.h>

#include <cmath>

#include "common/planner/shapes.hpp"

namespace mf::planner {
namespace {

TEST(AngularProfile, AcceleratesHoldsAndStopsOnTheTotalAngle) {
  const AngularProfile p(2.0, 10.0, 2 * M_PI * 3);
  EXPECT_DOUBLE_EQ(p.angle(0.1), 10.0 * 0.01 / 2);           // eq. A.11
  EXPECT_DOUBLE_EQ(p.angle(0.2), 4.0 / 20.0);                // eq. A.12 at t_accel
  EXPECT_DOUBLE_EQ(p.rate(1.0), 2.0);                        // constant part
  EXPECT_NEAR(p.angle(p.duration_s()), 6 * M_PI, 1e-12);     // eq. A.15 ends on 2 pi n
  EXPECT_DOUBLE_EQ(p.rate(p.duration_s()), 0.0);
  // Continuous everywhere: no jump between consecutive 1 ms samples larger than the peak rate allows.
  for (double t = 0; t < p.duration_s(); t += 0.001) EXPECT_LE(p.angle(t + 0.001) - p.angle(t), 2.0 * 0.001 + 1e-12);
}

TEST(AngularProfile, TooShortForOmegaMaxPeaksLowerAndStillStopsOnTheAngle) {
  const AngularProfile p(10.0, 1.0, 1.0);
  EXPECT_LT(p.peak_rate(), 10.0);
  EXPECT_NEAR(p.angle(p.duration_s()), 1.0, 1e-12);
}

TEST(Circle, PassesThroughItsAnalyticPoints) {
  ShapeSpec s;
  s.start_m = {0.05, -0.02};
  s.radius_x_m = s.radius_y_m = 0.12;  // the 240 mm circle of §6.4
  s.max_speed_m_per_s = 0.2;
  s.loops = 2;
  const Ellipse c(s);
  EXPECT_TRUE(c.at(0).position_m.isApprox(s.start_m));
  // Find the instants where phi = pi/2, pi (left side -> bottom -> right side), and check the points.
  const auto& p = c.profile();
  auto time_of = [&](double phi) {
    double lo = 0, hi = c.duration_s();
    for (int i = 0; i < 200; ++i) ((p.angle((lo + hi) / 2) < phi) ? lo : hi) = (lo + hi) / 2;
    return lo;
  };
  EXPECT_TRUE(c.at(time_of(M_PI / 2)).position_m.isApprox(Eigen::Vector2d(0.05 + 0.12, -0.02 - 0.12), 1e-9));
  EXPECT_TRUE(c.at(time_of(M_PI)).position_m.isApprox(Eigen::Vector2d(0.05 + 0.24, -0.02), 1e-9));
  EXPECT_TRUE(c.at(c.duration_s()).position_m.isApprox(s.start_m, 1e-9));
  // Tangential speed is v_max while the rate is constant, and never more.
  double top = 0;
  for (double t = 0; t <= c.duration_s(); t += 0.001) top = std::max(top, c.at(t).velocity_m_per_s.norm());
  EXPECT_NEAR(top, 0.2, 1e-9);
  EXPECT_NEAR(c.at(c.duration_s() / 2).velocity_m_per_s.norm(), 0.2, 1e-9);
}

TEST(Ellipse, NeverExceedsVmaxAlongTheLongSide) {
  ShapeSpec s;
  s.radius_x_m = 0.3;
  s.radius_y_m = 0.1;
  s.max_speed_m_per_s = 0.3;
  const Ellipse e(s);
  double top = 0;
  for (double t = 0; t <= e.duration_s(); t += 0.001) top = std::max(top, e.at(t).velocity_m_per_s.norm());
  EXPECT_NEAR(top, 0.3, 1e-6);
}

TEST(FigureEight, ReachesVmaxWhereThePathCrossesItself) {
  ShapeSpec s;
  s.start_m = {-0.5, 0.0};
  s.radius_x_m = 0.5;
  s.radius_y_m = 0.2;  // r_x > 2 r_y, as in the thesis's tests
  s.max_speed_m_per_s = 0.5;
  const FigureEight f(s);
  EXPECT_DOUBLE_EQ(f.profile().peak_rate(), 0.5 * std::cos(std::atan(2 * 0.2 / 0.5)) / 0.5);  // eq. A.18
  double top = 0;
  for (double t = 0; t <= f.duration_s(); t += 0.0005) top = std::max(top, f.at(t).velocity_m_per_s.norm());
  EXPECT_NEAR(top, 0.5, 1e-4);
  // The crossing: x = x0 + r_x, y = y0, at phi = pi/2 (inside the constant-rate part here).
  const auto& p = f.profile();
  double lo = 0, hi = f.duration_s();
  for (int i = 0; i < 200; ++i) ((p.angle((lo + hi) / 2) < M_PI / 2) ? lo : hi) = (lo + hi) / 2;
  const PathPoint at = f.at(lo);
  EXPECT_LT(at.position_m.norm(), 1e-9);  // x0 + r_x = 0, y0 = 0
  EXPECT_NEAR(at.velocity_m_per_s.norm(), 0.5, 1e-9);
  EXPECT_TRUE(f.at(f.duration_s()).position_m.isApprox(s.start_m, 1e-9));
}

TEST(Shapes, RefuseImpossibleSpecs) {
  ShapeSpec s;
  s.loops = 0;
  EXPECT_THROW(Ellipse{s}, std::invalid_argument);
  s.loops = 1;
  s.radius_x_m = -1;
  EXPECT_THROW(FigureEight{s}, std::invalid_argument);
}

}  // namespace
}  // namespace mf::planner
