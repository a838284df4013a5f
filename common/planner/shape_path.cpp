#include "common/planner/shape_path.hpp"

#include <algorithm>
#include <cmath>

#include "common/planner/shapes.hpp"

namespace mf::planner {

Eigen::Vector2d shape_start(const ShapeRequest& r, const Eigen::Vector2d& here_m) {
  if (!r.centred) return here_m;
  const bool box = r.kind == ShapeRequest::kRectangle;
  return {r.centre_m.x() - (box ? r.width_m / 2 : r.radius_x_m), r.centre_m.y() - (box ? r.height_m / 2 : 0.0)};
}

std::vector<Vector6> shape_waypoints(const ShapeRequest& r, const Vector6& from, double spacing_m) {
  std::vector<Vector6> poses;
  const auto at = [&](const Eigen::Vector2d& xy) {
    Vector6 p = from;
    p.head<2>() = xy;
    poses.push_back(p);
  };
  if (!(r.speed_m_per_s > 0) || !(r.acceleration_m_per_s2 > 0) || !(spacing_m > 0)) return poses;
  const Eigen::Vector2d start = shape_start(r, from.head<2>());
  poses.push_back(from);
  at(start);
  if (r.kind == ShapeRequest::kRectangle) {
    if (r.width_m == 0 || r.height_m == 0) return {};
    at(start + Eigen::Vector2d(r.width_m, 0));
    at(start + Eigen::Vector2d(r.width_m, r.height_m));
    at(start + Eigen::Vector2d(0, r.height_m));
    at(start);
    return poses;
  }
  if (!(r.radius_x_m > 0) || !(r.radius_y_m > 0)) return {};
  ShapeSpec spec;
  spec.start_m = start;
  spec.radius_x_m = r.radius_x_m;
  spec.radius_y_m = r.radius_y_m;
  spec.max_speed_m_per_s = r.speed_m_per_s;
  spec.acceleration_m_per_s2 = r.acceleration_m_per_s2;
  spec.loops = 1;
  // Sampled in time at the path's top speed: never more than spacing_m of path between two samples.
  const auto sample = [&](const auto& shape) {
    const double dt = spacing_m / r.speed_m_per_s, end = shape.duration_s();
    for (double t = dt; t < end; t += dt) at(shape.at(t).position_m);
    at(shape.at(end).position_m);
  };
  if (r.kind == ShapeRequest::kFigureEight) sample(FigureEight(spec));
  else sample(Ellipse(spec));
  return poses;
}

std::vector<Vector6> shifted_shape_waypoints(const ShapeRequest& r, const Vector6& from, const Eigen::Vector2d& shift_m,
                                             double spacing_m) {
  ShapeRequest moved = r;
  moved.centre_m += shift_m;
  Vector6 start = from;
  if (!r.centred) start.head<2>() += shift_m;
  return shape_waypoints(moved, start, spacing_m);
}

}  // namespace mf::planner
