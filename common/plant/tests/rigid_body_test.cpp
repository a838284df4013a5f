#include "common/plant/rigid_body.hpp"

#include <gtest/gtest.h>

#include "common/geometry/euler.hpp"

namespace mf::plant {
namespace {

TEST(RigidBody, FreeFallIsExactParabola) {
  RigidBody b;
  b.place(Eigen::Vector3d(0, 0, 1), Eigen::Matrix3d::Identity());
  b.state().velocity_in_global_m_per_s = Eigen::Vector3d(0.5, 0, 2);
  for (int i = 0; i < 10000; ++i) b.step(1e-4, [](const BodyState&) { return BodyWrench{}; });
  const double t = 1.0;
  EXPECT_NEAR(b.origin_in_global().x(), 0.5 * t, 1e-9);
  EXPECT_NEAR(b.origin_in_global().z(), 1 + 2 * t - 0.5 * 9.81 * t * t, 1e-9);
}

TEST(RigidBody, TumblingEnergyAndAngularMomentumAreConserved) {
  RigidBody b;
  b.place(Eigen::Vector3d(0, 0, 0.006), mf::geometry::rotation_xyz(0.1, -0.2, 2.5));
  b.state().velocity_in_global_m_per_s = Eigen::Vector3d(0.3, -0.2, 1.0);
  b.state().omega_in_mover_rad_per_s = Eigen::Vector3d(2, -3, 5);  // off every principal axis
  const double e0 = b.energy();
  auto momentum = [&] {
    const auto& s = b.state();
    return Eigen::Vector3d(s.mover_to_global * b.params().inertia_kg_m2.cwiseProduct(s.omega_in_mover_rad_per_s));
  };
  const Eigen::Vector3d l0 = momentum();
  for (int i = 0; i < 100000; ++i) b.step(1e-4, [](const BodyState&) { return BodyWrench{}; });  // 10 s
  EXPECT_LT(std::abs(b.energy() - e0) / std::abs(e0), 1e-6);
  EXPECT_LT((momentum() - l0).norm() / l0.norm(), 1e-6);
}

TEST(RigidBody, UnlimitedYawHasNoGimbalTrouble) {
  RigidBody b;
  b.place(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  b.state().omega_in_mover_rad_per_s = Eigen::Vector3d(0, 0, 2 * M_PI);  // one turn a second
  for (int i = 0; i < 25000; ++i) b.step(1e-4, [](const BodyState&) { return BodyWrench{}; });
  // Two and a half turns: the mover is at 180 degrees, level.
  const Eigen::Vector3d e = mf::geometry::euler_xyz(b.state().mover_to_global.toRotationMatrix());
  EXPECT_NEAR(std::abs(e.z()), M_PI, 1e-6);
  EXPECT_NEAR(e.x(), 0, 1e-9);
  EXPECT_NEAR(e.y(), 0, 1e-9);
}

TEST(RigidBody, EulerRatesOfAPureYawRate) {
  const Eigen::Vector3d rates = euler_rates(Eigen::Vector3d(0.01, -0.02, 1.0), Eigen::Vector3d(0, 0, 0));
  EXPECT_NEAR(rates.norm(), 0, 1e-15);
  const Eigen::Vector3d e(0, 0, 0.7);
  EXPECT_NEAR(euler_rates(e, Eigen::Vector3d(0, 0, 3)).z(), 3, 1e-12);
}

}  // namespace
}  // namespace mf::plant
