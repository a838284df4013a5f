#pragma once
// Closed x-y paths driven by an angular profile (thesis Appendix A.1-A.2): circle and ellipse (eq. A.16), and the
// horizontal figure-eight (eq. A.17) with its peak angular rate (eq. A.18). Each starts at rest at (x0, y0), the
// left side of the path, and runs clockwise for the given number of loops.
#include <Eigen/Core>

#include "common/planner/angular_profile.hpp"

namespace mf::planner {

struct PathPoint {
  Eigen::Vector2d position_m;
  Eigen::Vector2d velocity_m_per_s;
};

struct ShapeSpec {
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();  // (x0, y0)
  double radius_x_m = 0.12;
  double radius_y_m = 0.12;
  double max_speed_m_per_s = 0.1;       // tangential
  double acceleration_m_per_s2 = 2.5;   // tangential
  int loops = 1;
};

class Ellipse {
 public:
  explicit Ellipse(const ShapeSpec& spec);  // a circle when the radii are equal
  PathPoint at(double t_s) const;
  double duration_s() const { return profile_.duration_s(); }
  const AngularProfile& profile() const { return profile_; }

 private:
  ShapeSpec spec_;
  AngularProfile profile_;
};

class FigureEight {
 public:
  explicit FigureEight(const ShapeSpec& spec);
  PathPoint at(double t_s) const;
  double duration_s() const { return profile_.duration_s(); }
  const AngularProfile& profile() const { return profile_; }
  // eq. A.18: the angular rate at which the tangential speed peaks at v_max where the path crosses itself.
  static double omega_max(double max_speed, double radius_x, double radius_y);

 private:
  ShapeSpec spec_;
  AngularProfile profile_;
};

}  // namespace mf::planner
