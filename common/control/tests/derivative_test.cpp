#include "common/control/derivative.hpp"

#include <gtest/gtest.h>

namespace mf::control {
namespace {

DerivativeSettings settings(double tau = 0.004) {
  DerivativeSettings s;
  s.controller_period_s = 0.001;
  s.measurement_period_s = 0.001;
  s.filter_time_constant_s = tau;
  s.kick_threshold = Vector6::Constant(1.0);
  return s;
}

Vector6 axis_x(double v) {
  Vector6 out = Vector6::Zero();
  out[kX] = v;
  return out;
}

TEST(Derivative, FilterIsEquation44ForTheMagFloorTimeConstant) {
  Derivative d;
  d.configure(settings(0.004));
  d.update(axis_x(0), axis_x(0), 0);
  // The reference ramps at 0.4 m/s, the measurement stands: e-dot = 0.4, filtered 0.25 * 0.4 first.
  const auto& o = d.update(axis_x(0.0004), axis_x(0), 1);
  EXPECT_NEAR(o.error_rate[kX], 0.4, 1e-12);
  EXPECT_NEAR(o.filtered[kX], 0.25 * 0.4, 1e-12);
  const auto& o2 = d.update(axis_x(0.0008), axis_x(0), 2);
  EXPECT_NEAR(o2.filtered[kX], 0.75 * 0.1 + 0.25 * 0.4, 1e-12);
}

TEST(Derivative, DuplicateAndSkippedFramesGiveNoSpike) {
  // A 0.4 m/s ramp tracked exactly, but the sensor shows a duplicate then a skipped frame (Fig. 4.3, 4.4).
  Derivative d;
  d.configure(settings());
  const double v = 0.4;
  // Controller cycle n sees frame f(n): 0 1 2 2 4 5 6 (cycle 3 repeats frame 2; cycle 4 has skipped frame 3).
  const uint32_t frames[] = {0, 1, 2, 2, 4, 5, 6};
  for (int n = 0; n < 7; ++n) {
    const double r = v * 0.001 * n;
    const double x = v * 0.001 * frames[n];
    const auto& o = d.update(axis_x(r), axis_x(x), frames[n]);
    if (n > 0) {
      EXPECT_NEAR(o.measurement_rate[kX], v, 1e-9) << "cycle " << n;  // held on the duplicate, halved over two frames
      EXPECT_NEAR(o.error_rate[kX], 0.0, 1e-9) << "cycle " << n;
    }
  }
}

TEST(Derivative, NaiveDifferenceWouldSpikeOnTheSameFrames) {
  // The hazard the algorithm removes: without the frame counter the duplicate reads as a 0.4 m/s error rate.
  Derivative d;
  d.configure(settings());
  d.update(axis_x(0), axis_x(0), 0);
  d.update(axis_x(0.0004), axis_x(0.0004), 1);
  // Same measurement, but the counter claims a new frame: x-dot drops to 0 and e-dot jumps to 0.4.
  const auto& o = d.update(axis_x(0.0008), axis_x(0.0004), 2);
  EXPECT_NEAR(o.error_rate[kX], 0.4, 1e-9);
}

TEST(Derivative, StepKickIsRemoved) {
  Derivative d;
  d.configure(settings());
  d.update(axis_x(0), axis_x(0), 0);
  // An 8 mm step in the reference: r-dot = 8 m/s, above the 1 m/s threshold and above |x-dot| = 0.
  const auto& o = d.update(axis_x(0.008), axis_x(0), 1);
  EXPECT_TRUE(o.kick);
  EXPECT_NEAR(o.reference_rate[kX], 8.0, 1e-9);
  EXPECT_DOUBLE_EQ(o.error_rate[kX], 0.0);  // -x-dot, and x-dot is 0
  EXPECT_DOUBLE_EQ(o.filtered[kX], 0.0);
  // The mover then moves: the derivative is of the measurement alone, negative.
  const auto& o2 = d.update(axis_x(0.008), axis_x(0.0001), 2);
  EXPECT_FALSE(o2.kick);
  EXPECT_NEAR(o2.error_rate[kX], -0.1, 1e-9);
}

TEST(Derivative, LaserPeriodIsTwoMillisecondsPerFrame) {
  DerivativeSettings s = settings();
  s.measurement_period_s = 0.002;
  Derivative d;
  d.configure(s);
  d.update(axis_x(0), axis_x(0), 10);
  const auto& o = d.update(axis_x(0), axis_x(0.0002), 11);  // one 500 Hz frame later
  EXPECT_NEAR(o.measurement_rate[kX], 0.1, 1e-12);
}

TEST(Derivative, FrameCounterWrapIsAStepForward) {
  Derivative d;
  d.configure(settings());
  d.update(axis_x(0), axis_x(0), 0xFFFFFFFFu);
  const auto& o = d.update(axis_x(0), axis_x(0.0001), 0u);
  EXPECT_NEAR(o.measurement_rate[kX], 0.1, 1e-12);
}

}  // namespace
}  // namespace mf::control
