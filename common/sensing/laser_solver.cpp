#include "common/sensing/laser_solver.hpp"

#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "common/geometry/euler.hpp"

namespace mf::sensing {

const char* laser_solve_status_name(LaserSolveStatus s) {
  switch (s) {
    case LaserSolveStatus::kSolved: return "solved";
    case LaserSolveStatus::kTooFewTop: return "not solvable: fewer than three top heads";
    case LaserSolveStatus::kTooFewSide: return "not solvable: needs two heads on one side and one on the other";
    case LaserSolveStatus::kDegenerate: return "not solvable: degenerate geometry";
    case LaserSolveStatus::kNonFinite: return "not solvable: a reading is not finite";
  }
  return "?";
}

LaserSolveStatus solve_in_frame(const LaserRig& rig, const double* h, const bool* valid, PoseInFrame& out) {
  // §5.3.1, eq. 5.1-5.3: the point each beam hit, P = P_h + (reference - h) d (for the thesis's head directions,
  // z_h - 50 + h on top, x_h + 150 - h and y_h - 150 + h on the sides).
  Eigen::Vector3d point[kLaserHeads];
  Eigen::Matrix<double, 3, 4> top;
  int n_top = 0;
  int side_x[2], n_x = 0, side_y[2], n_y = 0;  // heads on the -x (yz) plate, on the +y (xz) plate
  for (int k = 0; k < kLaserHeads; ++k) {
    if (!valid[k]) continue;
    if (!std::isfinite(h[k])) return LaserSolveStatus::kNonFinite;
    const LaserHead& head = rig.heads[k];
    point[k] = head.emitter_in_frame_m + (head.reference_m - h[k]) * head.direction_in_frame;
    switch (head.plate) {
      case Plate::kTop: if (n_top < 4) top.col(n_top++) = point[k]; break;
      case Plate::kMinusX: if (n_x < 2) side_x[n_x++] = k; break;
      case Plate::kPlusY: if (n_y < 2) side_y[n_y++] = k; break;
    }
  }
  if (n_top < 3) return LaserSolveStatus::kTooFewTop;
  if (!((n_x == 2 && n_y >= 1) || (n_y == 2 && n_x >= 1))) return LaserSolveStatus::kTooFewSide;

  // §5.3.2: the top normal is the last left-singular vector of the zero-mean points, turned to +z.
  const Eigen::Vector3d p_xy = top.leftCols(n_top).rowwise().mean();
  Eigen::Matrix<double, 3, 4> centred = Eigen::Matrix<double, 3, 4>::Zero();
  centred.leftCols(n_top) = top.leftCols(n_top).colwise() - p_xy;
  const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 4>> svd(centred, Eigen::ComputeFullU);
  const auto sv = svd.singularValues();
  if (!(sv[1] > 1e-9 * sv[0])) return LaserSolveStatus::kDegenerate;  // collinear points: no plane
  Eigen::Vector3d n_xy = svd.matrixU().col(2);
  if (n_xy.z() < 0) n_xy = -n_xy;

  Eigen::Vector3d n_yz = Eigen::Vector3d::Zero();
  if (n_x == 2) {
    const Eigen::Vector3d p56 = point[side_x[1]] - point[side_x[0]];
    const Eigen::Vector3d c = p56.cross(n_xy);  // eq. 5.6
    if (!(c.norm() > 1e-12)) return LaserSolveStatus::kDegenerate;
    n_yz = c.normalized();
  }
  if (n_y == 2) {
    const Eigen::Vector3d p78 = point[side_y[1]] - point[side_y[0]];
    const Eigen::Vector3d c = n_xy.cross(p78);  // step 2: the xz normal from heads 7 and 8
    if (!(c.norm() > 1e-12)) return LaserSolveStatus::kDegenerate;
    const Eigen::Vector3d n_xz1 = c.normalized();
    const Eigen::Vector3d n_yz2 = n_xz1.cross(n_xy);      // step 3
    n_yz = n_x == 2 ? (n_yz + n_yz2).normalized() : n_yz2;  // step 4: the average of the two
  }
  const Eigen::Vector3d n_xz = n_xy.cross(n_yz);  // eq. 5.7, step 5

  // A point on each plane: the mean of its heads' points.
  Eigen::Vector3d p_yz = Eigen::Vector3d::Zero(), p_xz = Eigen::Vector3d::Zero();
  for (int i = 0; i < n_x; ++i) p_yz += point[side_x[i]] / n_x;
  for (int i = 0; i < n_y; ++i) p_xz += point[side_y[i]] / n_y;

  // eq. 5.8: the corner where the three planes meet.
  Eigen::Matrix3d a;
  a.row(0) = n_yz.transpose();
  a.row(1) = n_xz.transpose();
  a.row(2) = n_xy.transpose();
  const Eigen::Vector3d b(n_yz.dot(p_yz), n_xz.dot(p_xz), n_xy.dot(p_xy));
  const Eigen::Vector3d corner = a.partialPivLu().solve(b);

  out.mover_to_frame.col(0) = n_yz;  // eq. 5.9
  out.mover_to_frame.col(1) = n_xz;
  out.mover_to_frame.col(2) = n_xy;
  const Eigen::Vector3d t_i(rig.half_width_m, -rig.half_width_m, -rig.top_height_m);  // corner to bottom centre
  out.position_m = corner + out.mover_to_frame * t_i;                                  // eq. 5.11
  return out.position_m.allFinite() ? LaserSolveStatus::kSolved : LaserSolveStatus::kDegenerate;
}

LaserSolution solve_laser_pose(const LaserRig& rig, const double* displacement_m, const bool* valid) {
  double corrected[kLaserHeads];
  LaserSolution s;
  for (int k = 0; k < kLaserHeads; ++k) {
    corrected[k] = displacement_m[k] + rig.offsets_m[k];  // §5.4.1
    s.heads_used += valid[k] ? 1 : 0;
  }
  s.status = solve_in_frame(rig, corrected, valid, s.in_frame);
  if (s.status != LaserSolveStatus::kSolved) return s;
  to_global(rig, s.in_frame, s.position_in_global_m, s.mover_to_global);  // eq. 5.12-5.13
  s.euler_in_global_rad = mf::geometry::euler_xyz(s.mover_to_global);    // eq. 5.10
  return s;
}

}  // namespace mf::sensing
