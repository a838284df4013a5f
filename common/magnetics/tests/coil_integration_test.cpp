#include <gtest/gtest.h>

#include <cmath>

#include "common/magnetics/coil_integration.hpp"

namespace mf::magnetics {
namespace {

TEST(CoilMesh, CoversTheWindingVolumeWithAllTurns) {
  const CoilWinding w;
  const auto mesh = mesh_coil(w, MeshResolution{});
  // sum(weight) = N/(t H) * volume; the volume is H (W^2 - w^2).
  double total = 0;
  for (const auto& e : mesh) total += e.weight_m;
  const double t = (w.outer_width_m - w.inner_width_m) / 2;
  const double volume = w.height_m * (w.outer_width_m * w.outer_width_m - w.inner_width_m * w.inner_width_m);
  EXPECT_NEAR(total, w.turns / (t * w.height_m) * volume, 1e-9 * total);
  // A closed loop: the current elements sum to zero.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& e : mesh) sum += e.weight_m * e.direction;
  EXPECT_LT(sum.norm(), 1e-9 * total);
}

class CoilWrench : public ::testing::Test {
 protected:
  MagnetArray array = MagnetArray::halbach(HalbachSpec{});
  std::vector<CurrentElement> mesh = mesh_coil(CoilWinding{}, MeshResolution{});
  Eigen::Vector3d com{0, 0, 0.006};
};

TEST_F(CoilWrench, ConvergesWhenTheMeshIsRefined) {
  const auto fine = mesh_coil(CoilWinding{}, MeshResolution{}.refined());
  // Operating gaps and a 1 mm gap near the array's edge, where the field changes fastest.
  for (const CoilInMover c : {CoilInMover{0.0254, 0.0254, -0.006, 0}, CoilInMover{-0.05, 0.11, -0.002, 0.4},
                              CoilInMover{0.16, 0.02, -0.008, 0.785}, CoilInMover{-0.05, 0.11, -0.001, 0.4}}) {
    const Wrench a = integrate_coil_wrench(mesh, array, c, com);
    const Wrench b = integrate_coil_wrench(fine, array, c, com);
    EXPECT_LT((a - b).head<3>().norm() / b.head<3>().norm(), 0.005) << c.cx_m << " " << c.cy_m;
    EXPECT_LT((a - b).tail<3>().norm() / b.tail<3>().norm(), 0.005);
  }
}

// The worst of the study (mesh_convergence.hpp): a coil under the array's edge at a 1 mm gap, where the net force is
// small. What coil_integration.hpp promises there: under 5 % of that force, under 0.3 % of the force under a pole.
TEST_F(CoilWrench, UnderTheArraysEdgeAtA1mmGapTheMeshKeepsItsStatedBound) {
  const auto fine = mesh_coil(CoilWinding{}, MeshResolution{}.refined());
  const double edge = array.half_extent_m();
  const Wrench pole = integrate_coil_wrench(fine, array, {0.0254, 0.0254, -0.001, 0}, com);
  for (const CoilInMover c : {CoilInMover{edge, 0, -0.001, 0}, CoilInMover{edge, edge, -0.001, 0.3}}) {
    const Wrench a = integrate_coil_wrench(mesh, array, c, com);
    const Wrench b = integrate_coil_wrench(fine, array, c, com);
    const double change_n = (a - b).head<3>().norm();
    EXPECT_LT(change_n / b.head<3>().norm(), 0.05) << c.cx_m << " " << c.cy_m;
    EXPECT_LT(change_n / pole.head<3>().norm(), 0.003) << c.cx_m << " " << c.cy_m;
    EXPECT_LT((a - b).tail<3>().norm() / b.tail<3>().norm(), 0.05);
  }
}

TEST_F(CoilWrench, LiftsUnderAPoleWithTheRightMagnitude) {
  // Under a pole, at a 6 mm gap, the centred coil pushes the mover up or down by several N/A and nothing sideways.
  const Wrench w = integrate_coil_wrench(mesh, array, {0.0254, 0.0254, -0.006, 0}, com);
  EXPECT_GT(std::abs(w[2]), 3.0);
  EXPECT_LT(std::abs(w[2]), 8.0);
  EXPECT_LT(std::abs(w[0]), 1e-2);
  EXPECT_LT(std::abs(w[1]), 1e-2);
}

TEST_F(CoilWrench, RepeatsEveryQuarterTurnOfTheSquareCoil) {
  const CoilInMover a{0.03, -0.07, -0.005, 0.2};
  CoilInMover b = a;
  b.yaw_rad += M_PI / 2;
  EXPECT_LT((integrate_coil_wrench(mesh, array, a, com) - integrate_coil_wrench(mesh, array, b, com)).norm(), 1e-9);
}

TEST_F(CoilWrench, FarFromTheArrayThereIsNoForce) {
  const Wrench near = integrate_coil_wrench(mesh, array, {0.0254, 0.0254, -0.006, 0}, com);
  const Wrench far = integrate_coil_wrench(mesh, array, {0.6, 0.0, -0.006, 0}, com);
  EXPECT_LT(far.head<3>().norm(), 1e-3 * near.head<3>().norm());
}

TEST_F(CoilWrench, TorqueShiftsWithTheReferencePoint) {
  // T about another point = T + (com - other) x F: eq. 2.7 is consistent with eq. 2.6.
  const CoilInMover c{0.04, 0.01, -0.006, 0.1};
  const Eigen::Vector3d other(0.01, -0.02, 0.0);
  const Wrench a = integrate_coil_wrench(mesh, array, c, com);
  const Wrench b = integrate_coil_wrench(mesh, array, c, other);
  const Eigen::Vector3d expect = a.tail<3>() + (com - other).cross(a.head<3>());
  EXPECT_LT((b.tail<3>() - expect).norm(), 1e-9);
}

}  // namespace
}  // namespace mf::magnetics
