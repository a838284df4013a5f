#pragma once
// The wrench matrix Gamma (thesis §4.3, eq. 4.5): column i is the force and torque on the mover, in mover
// coordinates, per ampere in active coil i. Fixed size 6 x 36 (the most coils ever active, §4.3); columns past
// the active count are zero. Allocation-free: the 1 kHz path builds it every cycle.
#include <Eigen/Core>

#include "common/magnetics/harmonic_model.hpp"
#include "common/magnetics/wrench_table.hpp"

namespace mf::magnetics {

inline constexpr int kMaxActiveCoils = 36;
using WrenchMatrix = Eigen::Matrix<double, 6, kMaxActiveCoils>;

struct MoverPoseInGlobal {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // origin of frame m in g
  double alpha_rad = 0, beta_rad = 0, gamma_rad = 0;
};

// Coil centres (top of winding) in global coordinates; the stator's coils are aligned with the global axes.
struct CoilSet {
  int count = 0;
  Eigen::Matrix<double, 3, kMaxActiveCoils> position_in_global = Eigen::Matrix<double, 3, kMaxActiveCoils>::Zero();
};

// Gamma from the real-time harmonic model, relative yaw included: what the controller uses.
void harmonic_wrench_matrix(const HarmonicModel& model, const MoverPoseInGlobal& pose, const CoilSet& coils,
                            WrenchMatrix& gamma);

// One coil's wrench per ampere from the ground-truth table, for a mover at `origin` turned by `r` (yaw gamma).
Wrench table_coil_wrench(const WrenchTable& table, const Eigen::Matrix3d& r, const Eigen::Vector3d& origin, double gamma_rad,
                         const Eigen::Vector3d& coil_in_global);

// Gamma from the ground-truth table, including each coil's yaw relative to the mover: what the plant uses.
void table_wrench_matrix(const WrenchTable& table, const MoverPoseInGlobal& pose, const CoilSet& coils,
                         WrenchMatrix& gamma);

}  // namespace mf::magnetics
