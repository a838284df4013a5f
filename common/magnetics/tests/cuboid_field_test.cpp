#include <gtest/gtest.h>

#include <cmath>

#include "common/magnetics/cuboid_field.hpp"

namespace mf::magnetics {
namespace {

using V = Eigen::Vector3d;

TEST(CuboidField, UnitCubeTestVector) {
  const V b = cuboid_field({0.5, 0.5, 0.5}, {0, 0, 1}, {1, 1, 1});
  EXPECT_NEAR(b.x(), 0.015610, 5e-7);
  EXPECT_NEAR(b.y(), 0.015610, 5e-7);
  EXPECT_NEAR(b.z(), 0.0, 1e-12);
}

TEST(CuboidField, OblongObliqueTestVector) {
  const V b = cuboid_field({0.5, 1.0, 1.5}, {0.5, 0.5, 0}, {2, 2, 2});
  EXPECT_NEAR(b.x(), 0.0077324, 5e-8);
  EXPECT_NEAR(b.y(), 0.0065443, 5e-8);
  EXPECT_NEAR(b.z(), 0.0104790, 5e-8);
}

// On the straight line that extends an edge beyond the magnet, on both sides and near and far, B is the limit of the
// field at points 1e-9 m off the line (eq. 2.4's singular logarithms cancel in pairs there; cuboid_field.cpp).
TEST(CuboidField, OnTheExtensionOfEveryEdgeTheFieldIsItsLimit) {
  const V shapes[] = {V(0.0127, 0.0127, 0.005), V(0.5, 1.0, 1.5), V(0.003, 0.01, 0.002)};
  const V polarisations[] = {V(0, 0, 1.2), V(1.2, 0, 0), V(0, -1.2, 0), V(0.3, -0.5, 1.2)};
  int checked = 0;
  for (const V& half : shapes) {
    for (const V& j : polarisations) {
      for (int axis = 0; axis < 3; ++axis) {  // the edge runs along `axis`, at (+-, +-) of the other two
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        for (int corner = 0; corner < 4; ++corner) {
          for (double side : {-1.0, 1.0}) {
            for (double beyond : {0.01, 0.3, 1.0, 5.0}) {  // past the edge's end, in its own length
              V p;
              p[u] = (corner & 1 ? 1 : -1) * half[u];
              p[w] = (corner & 2 ? 1 : -1) * half[w];
              p[axis] = side * half[axis] * (1 + 2 * beyond);
              V off = V::Zero();
              off[u] = 1e-9;
              off[w] = 1e-9;
              const V on_line = cuboid_field(half, j, p);
              // The limit from points 1e-9 and 2e-9 m off the line, extrapolated to it (the field's slope near an
              // edge's end, a few hundred T/m, would move B by 1e-6 of itself in 1e-9 m).
              const V limit = 2 * cuboid_field(half, j, p + off) - cuboid_field(half, j, p + 2 * off);
              EXPECT_LT((on_line - limit).norm(), 1e-6 * limit.norm() + 1e-12)
                  << "half " << half.transpose() << " J " << j.transpose() << " at " << p.transpose() << ": "
                  << on_line.transpose() << " against the limit " << limit.transpose();
              ++checked;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 3 * 4 * 3 * 4 * 2 * 4);
}

// On its axis, a z-polarised cuboid's Bz is that of its two charged faces, each a uniformly charged rectangle:
// B = J / pi * atan(a b / (d sqrt(a^2 + b^2 + d^2))) at distance d (a closed form apart from eq. 2.4's nodes).
TEST(CuboidField, OnItsAxisBzIsThatOfTheTwoChargedFaces) {
  for (const V& half : {V(0.0127, 0.0127, 0.005), V(0.5, 1.0, 1.5), V(0.003, 0.01, 0.002)}) {
    const double a = half.x(), b = half.y(), c = half.z(), polarisation_t = 1.3;
    auto face = [&](double d) { return polarisation_t / M_PI * std::atan(a * b / (d * std::sqrt(a * a + b * b + d * d))); };
    for (double above : {0.001, 0.1, 1.0, 10.0}) {
      const double z = c + above * c;
      const double expected = face(z - c) - face(z + c);
      EXPECT_NEAR(cuboid_field(half, {0, 0, polarisation_t}, {0, 0, z}).z(), expected, 1e-12 + 1e-9 * expected)
          << half.transpose() << " at z " << z;
      // Below it, by symmetry, the same.
      EXPECT_NEAR(cuboid_field(half, {0, 0, polarisation_t}, {0, 0, -z}).z(), expected, 1e-12 + 1e-9 * expected);
    }
  }
}

}  // namespace
}  // namespace mf::magnetics
