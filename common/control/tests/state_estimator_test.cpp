#include "common/control/state_estimator.hpp"

#include <gtest/gtest.h>

namespace mf::control {
namespace {

EstimatorSettings settings(int delay) {
  EstimatorSettings s;
  s.delay_steps = delay;
  s.period_s = 0.001;
  s.velocity_filter_gain = 0.25;
  s.inertia << 2, 2, 2, 0.5, 0.5, 0.5;
  return s;
}

TEST(StateEstimator, ConstantVelocityIsPropagatedSevenSteps) {
  StateEstimator e;
  e.configure(settings(7));
  Vector6 x = Vector6::Zero(), v = Vector6::Zero();
  v[kX] = 0.5;
  EstimatorOutput o{};
  for (int n = 0; n < 50; ++n) {
    x[kX] = 0.5 * 0.001 * n;
    o = e.update(x, v);
    e.push_pd_effort(Vector6::Zero());
  }
  EXPECT_NEAR(o.velocity[kX], 0.5, 1e-12);
  EXPECT_NEAR(o.position[kX], x[kX] + 7 * 0.001 * 0.5, 1e-12);  // 3.5 mm ahead at 500 mm/s (§7.1)
}

TEST(StateEstimator, EffortsOfTheLastCyclesAccelerateTheEstimate) {
  // Hand-computed: from rest, F = 4 N on mass 2 kg pushed for the last 7 cycles: a = 2 m/s^2.
  StateEstimator e;
  e.configure(settings(7));
  Vector6 f = Vector6::Zero();
  f[kX] = 4;
  e.update(Vector6::Zero(), Vector6::Zero());
  for (int i = 0; i < 7; ++i) e.push_pd_effort(f);
  const auto& o = e.update(Vector6::Zero(), Vector6::Zero());
  // Seven pushes: F_{n-7}..F_{n-1} = 4 N and F_{n-8} = 0, so eq. 7.1 leaves v_{n-7,f} = 0.
  // eq. 7.2a: v = 7 * 4/2 * 1e-3 = 0.014 m/s. eq. 7.2b: x = sum_{i=0..6} i * 2e-3 * 1e-3 = 21 * 2e-6.
  EXPECT_NEAR(o.velocity[kX], 0.014, 1e-12);
  EXPECT_NEAR(o.position[kX], 21 * 2e-6, 1e-15);
}

TEST(StateEstimator, RotationsUseTheMomentOfInertia) {
  StateEstimator e;
  e.configure(settings(1));
  Vector6 f = Vector6::Zero();
  f[kGamma] = 1.0;  // N*m on 0.5 kg m^2
  e.update(Vector6::Zero(), Vector6::Zero());
  e.push_pd_effort(f);
  const auto& o = e.update(Vector6::Zero(), Vector6::Zero());
  EXPECT_NEAR(o.velocity[kGamma], 2.0 * 0.001, 1e-12);
}

TEST(StateEstimator, VelocityFilterIsEquation71) {
  StateEstimator e;
  e.configure(settings(0));
  Vector6 v = Vector6::Zero();
  e.update(Vector6::Zero(), v);  // v_f starts at the first measurement: 0
  Vector6 f = Vector6::Zero();
  f[kX] = 2;  // F_{n-1} with delay 0 is eq. 7.1's F_{n-8} role: a = 1 m/s^2
  e.push_pd_effort(f);
  v[kX] = 0.1;
  const auto& o = e.update(Vector6::Zero(), v);
  EXPECT_NEAR(o.velocity[kX], 0.25 * 0.1 + 0.75 * (0 + 1.0 * 0.001), 1e-12);
}

}  // namespace
}  // namespace mf::control
