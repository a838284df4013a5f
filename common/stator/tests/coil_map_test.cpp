#include <gtest/gtest.h>

#include <google/protobuf/text_format.h>

#include "common/config/loader.hpp"
#include "common/stator/coil_map.hpp"

namespace mf::stator {
namespace {

mf::config::Stator stator(const std::string& text) {
  mf::config::Stator s;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &s));
  return s;
}

TEST(CoilMap, PrototypeIsAnIdealGridAroundTheOrigin) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/prototype64-camera.textproto");
  const CoilMap map = CoilMap::from_config(inst.stator());
  ASSERT_EQ(map.coils().size(), 64u);
  EXPECT_TRUE(map.coils()[0].center_in_global_m.isApprox(Eigen::Vector3d(-0.2667, -0.2667, 0)));
  EXPECT_TRUE(map.coils()[63].center_in_global_m.isApprox(Eigen::Vector3d(0.2667, 0.2667, 0)));
  EXPECT_EQ(map.coils()[9].index, 9);  // row 1, column 1
  EXPECT_NEAR(map.coils()[9].center_in_global_m.x(), -0.2667 + 0.0762, 1e-12);
  EXPECT_DOUBLE_EQ(map.height_at(0.01, -0.02), 0.0);
}

TEST(CoilMap, MagFloorCornersAreReproducedAndHeightsInterpolated) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  const CoilMap map = CoilMap::from_config(inst.stator());
  ASSERT_EQ(map.coils().size(), 768u);
  const auto& s0 = inst.stator().sections(0).corners();
  EXPECT_TRUE(map.coils()[0].center_in_global_m.isApprox(
      Eigen::Vector3d(s0.first_row_first_col().x_m(), s0.first_row_first_col().y_m(), s0.first_row_first_col().z_m())));
  EXPECT_NEAR(map.coils()[95].center_in_global_m.z(), s0.last_row_last_col().z_m(), 1e-15);
  // At a coil centre the interpolated height is that coil's.
  const auto& c = map.coils()[40].center_in_global_m;
  EXPECT_NEAR(map.height_at(c.x(), c.y()), c.z(), 1e-12);
}

TEST(CoilMap, HeightOnASkewedMapFollowsEquations411To416) {
  // Four measured coils, not a rectangle: tl (0, 1, 3), tr (1.2, 1.1, 5), bl (0.1, 0, 1), br (1, -0.1, 2).
  const CoilMap map = CoilMap::from_config(stator(R"(
    sections { id: 0 rows: 2 cols: 2 measured {
      coil { x_m: 0.1 y_m: 0 z_m: 0.001 } coil { x_m: 1 y_m: -0.1 z_m: 0.002 }
      coil { x_m: 0 y_m: 1 z_m: 0.003 } coil { x_m: 1.2 y_m: 1.1 z_m: 0.005 } } })"));
  const double xr = 0.5, yr = 0.4;
  // By hand: y_t = 1 + (0.5 - 0)/(1.2 - 0) * 0.1, y_b = 0 + (0.5 - 0.1)/(1 - 0.1) * (-0.1),
  // k_y = (y_t - y_r)/(y_t - y_b); x_l = 0.1 + (0.4 - 0)/(1 - 0) * (0 - 0.1),
  // x_r = 1 + (0.4 + 0.1)/(1.1 + 0.1) * 0.2, k_x = (x_r_ref - x_l)/(x_r - x_l).
  const double yt = 1 + 0.5 / 1.2 * 0.1, yb = 0.4 / 0.9 * -0.1, ky = (yt - yr) / (yt - yb);
  const double xl = 0.1 + 0.4 * -0.1, xrr = 1 + 0.5 / 1.2 * 0.2, kx = (xr - xl) / (xrr - xl);
  const double expect = (1 - kx) * (1 - ky) * 0.003 + kx * (1 - ky) * 0.005 + (1 - kx) * ky * 0.001 + kx * ky * 0.002;
  EXPECT_NEAR(map.height_at(xr, yr), expect, 1e-15);
}

}  // namespace
}  // namespace mf::stator
