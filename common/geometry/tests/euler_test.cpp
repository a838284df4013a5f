#include <gtest/gtest.h>

#include <random>

#include "common/geometry/euler.hpp"

namespace mf::geometry {
namespace {

TEST(Euler, MatchesEquation22Elementwise) {
  const double a = 0.1, b = -0.2, g = 0.7;
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  ry << std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b);
  rz << std::cos(g), -std::sin(g), 0, std::sin(g), std::cos(g), 0, 0, 0, 1;
  EXPECT_TRUE(rotation_xyz(a, b, g).isApprox(rx * ry * rz, 1e-15));
}

TEST(Euler, RoundTripsRandomAngles) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3.1, 3.1), v(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d e(u(rng), v(rng), u(rng));
    EXPECT_TRUE(euler_xyz(rotation_xyz(e.x(), e.y(), e.z())).isApprox(e, 1e-9)) << e.transpose();
  }
}

TEST(Euler, GlobalToMoverUndoesThePose) {
  const Eigen::Matrix3d r = rotation_xyz(0.01, -0.02, 1.0);
  const Eigen::Vector3d m(0.1, -0.05, 0.006), local(0.03, 0.04, -0.006);
  EXPECT_TRUE(global_to_mover(r, m, m + r * local).isApprox(local, 1e-12));
}

}  // namespace
}  // namespace mf::geometry
