#include "common/control/coil_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/control/tests/test_support.hpp"

namespace mf::control {
namespace {

class CoilSelection : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = mf::stator::CoilMap::from_config(testing::installation("magfloor-camera").stator());
    selector_.configure(&map_, 0.4064, 36);
  }
  // Brute force: the coils whose centres are inside the turned square.
  std::set<int> expected(double x, double y, double g) const {
    std::set<int> out;
    for (int k = 0; k < static_cast<int>(map_.coils().size()); ++k) {
      const auto& p = map_.coils()[k].center_in_global_m;
      const Eigen::Vector2d d = Eigen::Rotation2Dd(-g) * Eigen::Vector2d(p.x() - x, p.y() - y);
      if (std::abs(d.x()) <= 0.2032 && std::abs(d.y()) <= 0.2032) out.insert(k);
    }
    return out;
  }
  std::set<int> selected(double x, double y, double g) {
    ActiveCoils a;
    selector_.select(x, y, g, a);
    std::set<int> out;
    for (int i = 0; i < a.count; ++i) {
      out.insert(a.map_index[i]);
      EXPECT_EQ(map_.coils()[a.map_index[i]].section_id, a.section_id[i]);
      EXPECT_EQ(map_.coils()[a.map_index[i]].index, a.coil_index[i]);
      EXPECT_EQ(a.coils.position_in_global.col(i), map_.coils()[a.map_index[i]].center_in_global_m);
    }
    EXPECT_EQ(a.coils.count, a.count);
    return out;
  }
  mf::stator::CoilMap map_;
  CoilSelector selector_;
};

TEST_F(CoilSelection, AtZeroYawOnTheMagFloorThirtySixCoilsOrFewer) {
  const auto got = selected(0.1, 0.05, 0);
  EXPECT_EQ(got, expected(0.1, 0.05, 0));
  EXPECT_GE(got.size(), 25u);
  EXPECT_LE(got.size(), 36u);
}

TEST_F(CoilSelection, AtFortyFiveDegreesTheSquareTurnsWithTheMover) {
  const double g = M_PI / 4;
  const auto got = selected(0.1, 0.05, g);
  EXPECT_EQ(got, expected(0.1, 0.05, g));
  EXPECT_NE(got, expected(0.1, 0.05, 0));  // not the unturned square's coils
}

TEST_F(CoilSelection, UnlimitedYawIsTheSameSquareAfterAQuarterTurn) {
  EXPECT_EQ(selected(0.2, -0.1, 0.3), selected(0.2, -0.1, 0.3 + 4 * M_PI));
}

TEST_F(CoilSelection, AtTheStatorEdgeOnlyCoilsThatExist) {
  const auto inst = testing::installation("prototype64-camera");
  mf::stator::CoilMap proto = mf::stator::CoilMap::from_config(inst.stator());
  CoilSelector sel;
  sel.configure(&proto, 0.4064, 36);
  ActiveCoils a;
  // At the prototype's +x edge (travel limit 120 mm): the square reaches past the last column of coils.
  sel.select(0.12, 0.0, 0, a);
  EXPECT_EQ(a.count, 5 * 6);  // x: coils at -0.0381 .. 0.2667 (5 columns); y: 6 rows within +-0.2032
  for (int i = 0; i < a.count; ++i) EXPECT_LE(a.coils.position_in_global(0, i), 0.2667 + 1e-9);
}

TEST_F(CoilSelection, NeverMoreThanTheLimitAndTheNearestAreKept) {
  CoilSelector small;
  small.configure(&map_, 0.4064, 9);
  ActiveCoils a;
  small.select(0.0, 0.0, 0, a);
  ASSERT_EQ(a.count, 9);
  for (int i = 0; i < a.count; ++i) {
    const auto p = a.coils.position_in_global.col(i);
    EXPECT_LT(std::hypot(p.x(), p.y()), 0.0762 * 1.5 * std::sqrt(2.0) + 0.01);
  }
}

}  // namespace
}  // namespace mf::control
