#pragma once
#include <Eigen/Core>

namespace mf::magnetics {

// Force (N) and torque (N*m) on the mover, per ampere of coil current, in mover coordinates; torque about the
// mover's centre of mass. Order as the rows of the wrench matrix (eq. 4.5): Fx Fy Fz Tx Ty Tz.
using Wrench = Eigen::Matrix<double, 6, 1>;

// Where a coil sits relative to the mover: the centre of the top of its winding (frame c) in mover coordinates,
// and its yaw relative to the mover (the mover rotates over fixed square coils). cz is negative below the array.
struct CoilInMover {
  double cx_m = 0;
  double cy_m = 0;
  double cz_m = 0;
  double yaw_rad = 0;
};

}  // namespace mf::magnetics
