#include "common/control/safety.hpp"

#include <gtest/gtest.h>

namespace mf::control {
namespace {

struct Case {
  Vector6 measured = Vector6::Zero(), reference = Vector6::Zero(), velocity = Vector6::Zero();
  ActiveCoils coils;
  SafetyInputs inputs() {
    SafetyInputs in;
    in.pose_valid = true;
    in.measured = &measured;
    in.reference = &reference;
    in.reference_velocity = &velocity;
    in.active = &coils;
    return in;
  }
};

Case resting_case() {
  Case c;
  c.measured[kZ] = c.reference[kZ] = 0.006;
  c.coils.count = 20;
  for (int i = 0; i < 20; ++i) c.coils.coils.position_in_global.col(i) = Eigen::Vector3d(0.0762 * (i % 5 - 2), 0.0762 * (i / 5 - 2), 0);
  c.coils.coils.count = 20;
  return c;
}

TEST(Safety, AllWellIsNoShutoff) {
  Case c = resting_case();
  SafetyMonitor m;
  EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kNone);
}

TEST(Safety, EachShutoffOfSection342) {
  SafetyMonitor m;
  {
    Case c = resting_case();
    auto in = c.inputs();
    in.cycles_since_new_frame = 5;
    EXPECT_EQ(m.check(in).reason, Shutoff::kPoseStale);
    in.cycles_since_new_frame = 4;
    EXPECT_EQ(m.check(in).reason, Shutoff::kNone);
    in.pose_stale = true;
    EXPECT_EQ(m.check(in).reason, Shutoff::kPoseStale);
  }
  {
    Case c = resting_case();
    c.measured[kY] = -0.0251;
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kXyError);
    c.measured[kY] = -0.0249;
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kNone);
  }
  {
    Case c = resting_case();
    c.reference[kGamma] = 4 * M_PI;  // two turns asked, mover at 0: far more than 5 degrees
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kYawError);
    c.measured[kGamma] = 4 * M_PI - 0.08;
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kNone);
  }
  {
    Case c = resting_case();
    c.measured[kZ] = 0.0085;  // every coil 8.5 mm below the array: 20 out of range
    const auto v = m.check(c.inputs());
    EXPECT_EQ(v.reason, Shutoff::kCoilsOutOfRange);
    EXPECT_EQ(v.coils_out_of_range, 20);
  }
  {
    Case c = resting_case();
    c.measured[kZ] = 0.006;
    c.measured[kBeta] = 0.02;  // tilted: coils on one side go past 8 mm, fewer than 13
    const auto v = m.check(c.inputs());
    EXPECT_GT(v.coils_out_of_range, 0);
    EXPECT_LE(v.coils_out_of_range, 12);
    EXPECT_EQ(v.reason, Shutoff::kNone);
  }
  {
    Case c = resting_case();
    c.velocity[kX] = 0.5;
    c.measured[kX] = -0.015;
    c.measured[kY] = -0.015;  // 21 mm behind a moving reference; each axis under 25 mm
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kRampLag);
    c.velocity[kX] = 0;
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kNone);
  }
  {
    Case c = resting_case();
    c.measured[kAlpha] = std::nan("");
    EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kPoseInvalid);
    Case d = resting_case();
    auto in = d.inputs();
    in.pose_valid = false;
    EXPECT_EQ(m.check(in).reason, Shutoff::kPoseInvalid);
  }
}

TEST(Safety, LaserInstallationsTripAtTenMillimetres) {
  SafetySettings s;
  s.max_xy_error_m = 0.010;
  SafetyMonitor m;
  m.configure(s);
  Case c = resting_case();
  c.measured[kX] = 0.0105;
  EXPECT_EQ(m.check(c.inputs()).reason, Shutoff::kXyError);
}

}  // namespace
}  // namespace mf::control
