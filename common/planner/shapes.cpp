#include "common/planner/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mf::planner {
namespace {

void check(const ShapeSpec& s) {
  if (!(s.radius_x_m > 0) || !(s.radius_y_m > 0) || !(s.max_speed_m_per_s > 0) || !(s.acceleration_m_per_s2 > 0) ||
      s.loops < 1)
    throw std::invalid_argument("a shape needs positive radii, speed and acceleration and at least one loop");
}

// omega_max = v_max / r and alpha = a / r (A.1), with the larger radius so no point of an ellipse exceeds v_max.
AngularProfile ellipse_profile(const ShapeSpec& s) {
  check(s);
  const double r = std::max(s.radius_x_m, s.radius_y_m);
  return AngularProfile(s.max_speed_m_per_s / r, s.acceleration_m_per_s2 / r, 2 * M_PI * s.loops);
}

}  // namespace

Ellipse::Ellipse(const ShapeSpec& spec) : spec_(spec), profile_(ellipse_profile(spec)) {}

PathPoint Ellipse::at(double t) const {
  const double phi = profile_.angle(t), w = profile_.rate(t);
  // eq. A.16
  return {{spec_.start_m.x() + spec_.radius_x_m * (1 + std::cos(phi + M_PI)), spec_.start_m.y() + spec_.radius_y_m * std::sin(phi + M_PI)},
          {-spec_.radius_x_m * std::sin(phi + M_PI) * w, spec_.radius_y_m * std::cos(phi + M_PI) * w}};
}

double FigureEight::omega_max(double v, double rx, double ry) { return v * std::cos(std::atan(2 * ry / rx)) / rx; }

FigureEight::FigureEight(const ShapeSpec& spec)
    : spec_(spec),
      profile_((check(spec), omega_max(spec.max_speed_m_per_s, spec.radius_x_m, spec.radius_y_m)),
               // the same ratio of acceleration to rate as the speed: alpha = omega_max * a / v_max
               omega_max(spec.max_speed_m_per_s, spec.radius_x_m, spec.radius_y_m) * spec.acceleration_m_per_s2 /
                   spec.max_speed_m_per_s,
               2 * M_PI * spec.loops) {}

PathPoint FigureEight::at(double t) const {
  const double phi = profile_.angle(t), w = profile_.rate(t);
  // eq. A.17: twice the frequency in y
  return {{spec_.start_m.x() + spec_.radius_x_m * (1 + std::cos(phi + M_PI)), spec_.start_m.y() + spec_.radius_y_m * std::sin(2 * phi + M_PI)},
          {-spec_.radius_x_m * std::sin(phi + M_PI) * w, 2 * spec_.radius_y_m * std::cos(2 * phi + M_PI) * w}};
}

}  // namespace mf::planner
