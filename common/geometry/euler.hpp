#pragma once
// XYZ Euler angles (thesis §2.2, eq. 2.2): R_xyz = Rx(alpha) Ry(beta) Rz(gamma) turns mover coordinates into
// global ones; its transpose R_g^m takes global vectors into the mover frame (eq. 2.1).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mf::geometry {

inline Eigen::Matrix3d rotation_xyz(double alpha_rad, double beta_rad, double gamma_rad) {
  return (Eigen::AngleAxisd(alpha_rad, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(beta_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(gamma_rad, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// The XYZ Euler angles of a rotation matrix R = Rx Ry Rz, with beta in [-pi/2, pi/2] and gamma in (-pi, pi].
inline Eigen::Vector3d euler_xyz(const Eigen::Matrix3d& r) {
  // R(0,2) = sin(beta); R(1,2) = -sin(alpha) cos(beta); R(2,2) = cos(alpha) cos(beta);
  // R(0,1) = -cos(beta) sin(gamma); R(0,0) = cos(beta) cos(gamma).
  const double beta = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  const double alpha = std::atan2(-r(1, 2), r(2, 2));
  const double gamma = std::atan2(-r(0, 1), r(0, 0));
  return {alpha, beta, gamma};
}

// A point given in global coordinates, in the mover frame (eq. 2.1): c^m = R_g^m (c^g - m^g).
inline Eigen::Vector3d global_to_mover(const Eigen::Matrix3d& r_mover_to_global, const Eigen::Vector3d& mover_pos_in_global,
                                       const Eigen::Vector3d& point_in_global) {
  return r_mover_to_global.transpose() * (point_in_global - mover_pos_in_global);
}

}  // namespace mf::geometry
