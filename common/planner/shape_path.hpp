#pragma once
// Where a shape runs, known before it runs: its start, and the poses it passes through, so that a shape can be
// checked against what the coils can hold (common/control/lift_check.hpp) before the planner accepts it.
#include <vector>

#include <Eigen/Core>

#include "common/planner/planner.hpp"

namespace mf::planner {

// The start of the path (x0, y0): `here_m` (the reference now), or for a centred shape its left point, a
// rectangle's first corner (Appendix A.1-A.2: each shape starts at rest at its left side).
Eigen::Vector2d shape_start(const ShapeRequest& r, const Eigen::Vector2d& here_m);

// The poses from `from` (the reference now) along the approach to the start and once around the path (every
// further loop retraces it), no farther apart than `spacing_m` along a curve; a rectangle by its corners. z,
// roll, pitch and yaw stay from's: a shape moves x and y only. Empty for a shape the planner refuses anyway
// (radii or sides of zero, no speed).
std::vector<Vector6> shape_waypoints(const ShapeRequest& r, const Vector6& from, double spacing_m);

// The same for `r` moved by `shift_m` in x and y, as a refusal's suggestion means it: a centred shape is moved and
// still approached from `from`; one that starts where the mover is starts from `from` moved likewise.
std::vector<Vector6> shifted_shape_waypoints(const ShapeRequest& r, const Vector6& from, const Eigen::Vector2d& shift_m,
                                             double spacing_m);

}  // namespace mf::planner
