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
}  // namespace
}  // namespace mf::magnetics
