#pragma once
// The mover's principal moments of inertia, from its mass and outer size as a uniform box (thesis §3.1 gives the
// mass and the 337 x 337 x 26 mm size; the plant and the state estimator, §7.1, both need the moments).
#include <Eigen/Core>

namespace mf::geometry {

inline Eigen::Vector3d box_inertia(double mass_kg, double size_x_m, double size_y_m, double size_z_m) {
  const double xx = size_x_m * size_x_m, yy = size_y_m * size_y_m, zz = size_z_m * size_z_m;
  return {mass_kg * (yy + zz) / 12.0, mass_kg * (xx + zz) / 12.0, mass_kg * (xx + yy) / 12.0};
}

}  // namespace mf::geometry
