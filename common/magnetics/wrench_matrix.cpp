#include "common/magnetics/wrench_matrix.hpp"

#include "common/geometry/euler.hpp"

namespace mf::magnetics {

void harmonic_wrench_matrix(const HarmonicModel& model, const MoverPoseInGlobal& pose, const CoilSet& coils,
                            WrenchMatrix& gamma) {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose.alpha_rad, pose.beta_rad, pose.gamma_rad);
  gamma.setZero();
  for (int i = 0; i < coils.count; ++i) {
    const Eigen::Vector3d c = mf::geometry::global_to_mover(r, pose.position_m, coils.position_in_global.col(i));  // eq. 2.1
    gamma.col(i) = model.wrench(c.x(), c.y(), c.z());
  }
}

void table_wrench_matrix(const WrenchTable& table, const MoverPoseInGlobal& pose, const CoilSet& coils,
                         WrenchMatrix& gamma) {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose.alpha_rad, pose.beta_rad, pose.gamma_rad);
  gamma.setZero();
  for (int i = 0; i < coils.count; ++i) {
    const Eigen::Vector3d c = mf::geometry::global_to_mover(r, pose.position_m, coils.position_in_global.col(i));
    // A coil aligned with the global axes is turned by -gamma in the mover frame (tilt neglected).
    gamma.col(i) = table.lookup({c.x(), c.y(), c.z(), -pose.gamma_rad});
  }
}

}  // namespace mf::magnetics
