#pragma once
#include <Eigen/Core>

namespace mf::planner {

// x, y, z (m) and alpha, beta, gamma (rad) in global coordinates; efforts in N and N*m in the same order.
using Vector6 = Eigen::Matrix<double, 6, 1>;
enum Axis { kX = 0, kY = 1, kZ = 2, kAlpha = 3, kBeta = 4, kGamma = 5 };

}  // namespace mf::planner
