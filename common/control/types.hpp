#pragma once
#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace mf::control {

// x, y, z (m) and alpha, beta, gamma (rad) in global coordinates; efforts in N and N*m in the same order.
using Vector6 = Eigen::Matrix<double, 6, 1>;
enum Axis { kX = 0, kY = 1, kZ = 2, kAlpha = 3, kBeta = 4, kGamma = 5 };
inline constexpr int kAxes = 6;

}  // namespace mf::control
