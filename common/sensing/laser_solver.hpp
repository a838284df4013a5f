#pragma once
// Laser displacements to the mover's 6-D pose (thesis §5.3): points per head (eq. 5.1-5.3), the top plane's normal
// by SVD of the zero-mean points with its sign checked, the side normals by cross products with the two yz normals
// averaged (eq. 5.6-5.7 and the five steps after them), the three planes' intersection (eq. 5.8), the rotation and
// its XYZ Euler angles (eq. 5.9-5.10), the corner-to-bottom-centre translation (eq. 5.11) and the frame-to-global
// transform (eq. 5.12-5.13). Solves with one or two heads obstructed as long as three top heads, two on one side
// and one on the other remain (§5.3.2). Allocation-free.
#include "common/sensing/laser_geometry.hpp"

namespace mf::sensing {

enum class LaserSolveStatus : uint8_t {
  kSolved,
  kTooFewTop,        // fewer than three top heads valid
  kTooFewSide,       // not two heads on one side and one on the other
  kDegenerate,       // the points do not span the planes (a collinear top set, crossing planes)
  kNonFinite,        // a reading that is NaN or infinite was marked valid
};
const char* laser_solve_status_name(LaserSolveStatus s);

struct LaserSolution {
  LaserSolveStatus status = LaserSolveStatus::kTooFewTop;
  PoseInFrame in_frame;
  Eigen::Vector3d position_in_global_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d mover_to_global = Eigen::Matrix3d::Identity();
  Eigen::Vector3d euler_in_global_rad = Eigen::Vector3d::Zero();  // alpha, beta, gamma (gamma wrapped)
  int heads_used = 0;
};

// `displacement_m` as read (offsets are added here), `valid` per head.
LaserSolution solve_laser_pose(const LaserRig& rig, const double* displacement_m, const bool* valid);
// The pose in frame coordinates only (no offsets, no frame transform): the step calibration needs.
LaserSolveStatus solve_in_frame(const LaserRig& rig, const double* displacement_m, const bool* valid, PoseInFrame& out);

}  // namespace mf::sensing
