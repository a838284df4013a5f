#include "common/magnetics/wrench_matrix.hpp"

#include "common/geometry/euler.hpp"

namespace mf::magnetics {

void harmonic_wrench_matrix(const HarmonicModel& model, const MoverPoseInGlobal& pose, const CoilSet& coils,
                            WrenchMatrix& gamma) {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose.alpha_rad, pose.beta_rad, pose.gamma_rad);
  // Every coil is aligned with the global axes, so each is turned by -gamma against the mover (tilt neglected, as
  // in the plant's table_coil_wrench).
  const RelativeYaw yaw = RelativeYaw::of(-pose.gamma_rad);
  gamma.setZero();
  for (int i = 0; i < coils.count; ++i) {
    const Eigen::Vector3d c = mf::geometry::global_to_mover(r, pose.position_m, coils.position_in_global.col(i));  // eq. 2.1
    gamma.col(i) = model.wrench(c.x(), c.y(), c.z(), yaw);
  }
}

Wrench table_coil_wrench(const WrenchTable& table, const Eigen::Matrix3d& r, const Eigen::Vector3d& origin, double gamma,
                         const Eigen::Vector3d& coil_in_global) {
  const Eigen::Vector3d c = mf::geometry::global_to_mover(r, origin, coil_in_global);
  // A coil aligned with the global axes is turned by -gamma in the mover frame (tilt neglected).
  return table.lookup({c.x(), c.y(), c.z(), -gamma});
}

void table_wrench_matrix(const WrenchTable& table, const MoverPoseInGlobal& pose, const CoilSet& coils,
                         WrenchMatrix& gamma) {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose.alpha_rad, pose.beta_rad, pose.gamma_rad);
  gamma.setZero();
  for (int i = 0; i < coils.count; ++i)
    gamma.col(i) = table_coil_wrench(table, r, pose.position_m, pose.gamma_rad, coils.position_in_global.col(i));
}

}  // namespace mf::magnetics
