#include "common/control/allocation.hpp"

#include <gtest/gtest.h>

#include <random>

#include "common/control/coil_selection.hpp"
#include "common/control/tests/test_support.hpp"

namespace mf::control {
namespace {

using mf::magnetics::WrenchMatrix;

// Gamma of the 36 coils under a mover levitating 6 mm above the ideal 76.2 mm grid, from the harmonic model.
WrenchMatrix levitation_gamma(double x, double y, int* count) {
  mf::magnetics::CoilSet coils;
  int n = 0;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) coils.position_in_global.col(n++) = Eigen::Vector3d((c - 2.5) * 0.0762, (r - 2.5) * 0.0762, 0);
  coils.count = n;
  mf::magnetics::MoverPoseInGlobal pose;
  pose.position_m = {x, y, 0.006};
  WrenchMatrix g;
  mf::magnetics::harmonic_wrench_matrix(testing::harmonic_model(), pose, coils, g);
  *count = n;
  return g;
}

TEST(Allocation, PseudoInverseMakesTheWrenchWithTheLeastNorm) {
  int n = 0;
  const WrenchMatrix g = levitation_gamma(0.011, -0.007, &n);
  Wrench6 w;
  w << 3, -2, 64, 0.2, -0.1, 0.3;
  std::array<bool, 36> use{};
  use.fill(true);
  CurrentVector i;
  ASSERT_TRUE(WrenchAllocator::pseudo_inverse_solve(g, use, n, w, i));
  EXPECT_LT((g * i - w).norm(), 1e-9);
  // Any other solution i + z with z in the null space of Gamma has a larger norm.
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  const Eigen::Matrix<double, 36, 36> projector =
      Eigen::Matrix<double, 36, 36>::Identity() - g.transpose() * (g * g.transpose()).inverse() * g;
  for (int k = 0; k < 20; ++k) {
    CurrentVector z;
    for (int j = 0; j < 36; ++j) z[j] = nd(rng);
    z = projector * z;
    ASSERT_LT((g * (i + z) - w).norm(), 1e-6);
    EXPECT_GT((i + z).norm(), i.norm());
  }
  // And it is orthogonal to that null space: the minimum-norm property itself.
  EXPECT_LT((projector * i).norm(), 1e-9 * i.norm());
}

TEST(Allocation, WithinTheLimitItIsThePlainPseudoInverse) {
  int n = 0;
  const WrenchMatrix g = levitation_gamma(0, 0, &n);
  WrenchAllocator a;
  a.configure({});
  Wrench6 w;
  w << 0, 0, 64, 0, 0, 0;
  const auto& r = a.allocate(g, n, w);
  EXPECT_EQ(r.status, AllocationStatus::kExact);
  EXPECT_EQ(r.saturated, 0);
  EXPECT_LT((r.achieved - w).norm(), 1e-9);
}

TEST(Allocation, ReallocationReachesTheWrenchAPlainClampMisses) {
  int n = 0;
  const WrenchMatrix g = levitation_gamma(0.019, 0.0127, &n);
  // A hard push: the minimum-norm solution puts more than 9 A into a few coils.
  Wrench6 w;
  w << 40, -25, 150, 0.5, -0.5, 0.8;
  std::array<bool, 36> use{};
  use.fill(true);
  CurrentVector plain;
  ASSERT_TRUE(WrenchAllocator::pseudo_inverse_solve(g, use, n, w, plain));
  // Scaled so that the largest minimum-norm current is 11 A: over the limit, yet makeable by the others.
  w *= 11.0 / plain.cwiseAbs().maxCoeff();
  plain *= 11.0 / plain.cwiseAbs().maxCoeff();
  int over = 0;
  for (int i = 0; i < n; ++i) over += std::abs(plain[i]) > 9;
  ASSERT_GE(over, 1);
  ASSERT_LT(over, 8);
  const CurrentVector clamped = plain.cwiseMax(-9).cwiseMin(9);
  const double clamp_miss = (g * clamped - w).norm();

  WrenchAllocator a;
  a.configure({});
  const auto& r = a.allocate(g, n, w);
  EXPECT_EQ(r.status, AllocationStatus::kReallocated);
  EXPECT_GE(r.saturated, over);
  EXPECT_LE(r.current_a.cwiseAbs().maxCoeff(), 9 + 1e-12);
  EXPECT_LT((r.achieved - w).norm(), 1e-5 * w.norm());
  EXPECT_GT(clamp_miss, 100 * (r.achieved - w).norm());
  // It costs more energy than the infeasible minimum-norm solution, as §4.3.1 says.
  EXPECT_GT(r.current_a.squaredNorm(), plain.squaredNorm());
}

TEST(Allocation, StopsAtEightSaturatedCoils) {
  int n = 0;
  const WrenchMatrix g = levitation_gamma(0, 0, &n);
  Wrench6 w;
  w << 0, 0, 2000, 0, 0, 0;  // beyond what 36 coils at 9 A can make
  WrenchAllocator a;
  a.configure({});
  const auto& r = a.allocate(g, n, w);
  EXPECT_EQ(r.status, AllocationStatus::kSaturated);
  EXPECT_GE(r.saturated, 8);
  EXPECT_LE(r.current_a.cwiseAbs().maxCoeff(), 9 + 1e-12);
}

TEST(Allocation, TooFewCoilsIsSingularNotGarbage) {
  int n = 0;
  const WrenchMatrix g = levitation_gamma(0, 0, &n);
  WrenchAllocator a;
  a.configure({});
  Wrench6 w;
  w << 0, 0, 64, 0, 0, 0;
  const auto& r = a.allocate(g, 2, w);  // two coils cannot make six independent components
  EXPECT_EQ(r.status, AllocationStatus::kSingular);
  EXPECT_EQ(r.current_a.cwiseAbs().maxCoeff(), 0.0);
}

// §6.4: "infinite rotation is not possible" with the mover's centre over a coil's centre, since at 45 deg of yaw "many
// of the coil centers would align with gaps in the Halbach array", while "between two coils sufficient levitation
// force can be provided throughout the entire 360 deg rotation". The same holds between four coils (where the
// prototype's and the MagFloor's origins are). The coils the controller selects on the prototype, its model's Gamma.
TEST(Allocation, AtFortyFiveDegreesOfYawOnlyBetweenTwoCoilsLifts) {
  const auto inst = testing::installation("prototype64-camera");
  const auto map = mf::stator::CoilMap::from_config(inst.stator());
  CoilSelector selector;
  selector.configure(&map, inst.controller().allocation().activation_square_m(), mf::magnetics::kMaxActiveCoils);
  auto hover = [&](double x, double y, double yaw_deg) {
    mf::magnetics::MoverPoseInGlobal pose;
    pose.position_m = {x, y, 0.006};
    pose.gamma_rad = yaw_deg * 3.14159265358979 / 180;
    ActiveCoils active;
    selector.select(x, y, pose.gamma_rad, active);
    WrenchMatrix g;
    mf::magnetics::harmonic_wrench_matrix(testing::harmonic_model(), pose, active.coils, g);
    WrenchAllocator a;
    a.configure({});
    Wrench6 w;
    w << 0, 0, inst.movers(0).mass_kg() * 9.81, 0, 0, 0;
    return a.allocate(g, active.count, w);
  };
  const double half_pitch = 0.0381;
  for (const double yaw : {0.0, 45.0}) {
    const auto& r = hover(0, -half_pitch, yaw);
    EXPECT_NE(r.status, AllocationStatus::kSaturated) << "between two coils, yaw " << yaw;
    EXPECT_LT(r.current_a.cwiseAbs().maxCoeff(), 4.0) << "between two coils, yaw " << yaw;
  }
  EXPECT_LT(hover(-half_pitch, -half_pitch, 0).current_a.cwiseAbs().maxCoeff(), 4.0) << "over a coil, yaw 0";
  EXPECT_EQ(hover(-half_pitch, -half_pitch, 45).status, AllocationStatus::kSaturated) << "over a coil, yaw 45";
  EXPECT_EQ(hover(0, 0, 45).status, AllocationStatus::kSaturated) << "between four coils, yaw 45";
}

}  // namespace
}  // namespace mf::control
