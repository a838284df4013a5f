#include "common/sensing/pose_fusion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/config/loader.hpp"

namespace mf::sensing {
namespace {

constexpr double kDeg = M_PI / 180;

Pose6 at_yaw(double yaw) {
  Pose6 p = Pose6::Zero();
  p[2] = 0.006;
  p[5] = yaw;
  return p;
}

TEST(YawUnwrap, PassesTheWrapAndCountsTurnsBothWays) {
  mf::geometry::YawUnwrap u;
  EXPECT_NEAR(u.update(179 * kDeg), 179 * kDeg, 1e-12);
  EXPECT_NEAR(u.update(-179 * kDeg), 181 * kDeg, 1e-12);  // Algorithm 4.2's example
  // Five turns forward in 10 degree steps, then seven back.
  double truth = 181 * kDeg;
  for (int i = 0; i < 180; ++i) {
    truth += 10 * kDeg;
    ASSERT_NEAR(u.update(std::remainder(truth, 2 * M_PI)), truth, 1e-9);
  }
  for (int i = 0; i < 252; ++i) {
    truth -= 10 * kDeg;
    ASSERT_NEAR(u.update(std::remainder(truth, 2 * M_PI)), truth, 1e-9);
  }
  EXPECT_NEAR(truth, 181 * kDeg - 2 * 360 * kDeg, 1e-9);
}

TEST(PoseFusion, CameraPosesPassThroughUnwrappedWithTheirFrameCounter) {
  PoseFusion f;
  FusionSettings s;
  f.configure(s);
  int64_t t = 1'000'000'000;
  f.camera(100, t, true, at_yaw(179 * kDeg));
  auto o = f.update(t);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->frame_number, 100u);
  EXPECT_EQ(o->source, PoseSource::kCamera);
  t += 1'000'000;
  f.camera(101, t, true, at_yaw(-179 * kDeg));
  o = f.update(t);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->frame_number, 101u);
  EXPECT_NEAR(o->pose[5], 181 * kDeg, 1e-12);
  // A skipped frame: the counter says so.
  t += 2'000'000;
  f.camera(103, t, true, at_yaw(-178 * kDeg));
  EXPECT_EQ(f.update(t)->frame_number, 103u);
}

TEST(PoseFusion, OccludedFramesBringNothingAndFiveMissingFramesAreStale) {
  PoseFusion f;
  f.configure({});
  int64_t t = 1'000'000'000;
  f.camera(1, t, true, at_yaw(0));
  ASSERT_TRUE(f.update(t));
  for (int i = 2; i <= 5; ++i) {
    t += 1'000'000;
    f.camera(i, t, false, Pose6::Zero());  // occluded
    EXPECT_FALSE(f.update(t)) << i;
  }
  t += 1'500'000;  // 5.5 frames since the last good one
  auto o = f.update(t);
  ASSERT_TRUE(o);
  EXPECT_TRUE(o->stale);
  EXPECT_TRUE(o->valid);
  t += 1'000'000;
  f.camera(7, t, true, at_yaw(0));
  o = f.update(t);
  ASSERT_TRUE(o);
  EXPECT_FALSE(o->stale);
  EXPECT_EQ(o->frame_number, 7u);
}

TEST(PoseFusion, LaserPreferredAndAFallbackToTheCameraDoesNotJump) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/prototype64-laser.textproto");
  FusionSettings s;
  s.has_laser = true;
  s.rig = laser_rig(inst.sensors().laser());
  PoseFusion f;
  f.configure(s);
  // The laser sees the mover at x = 1 mm; the camera, calibrated a little differently, at x = 1.3 mm.
  PoseInFrame pf;
  pf.position_m = Eigen::Vector3d(0.001, 0, 0);
  const auto r = expected_readings(s.rig, pf);
  double h[8];
  bool v[8];
  for (int k = 0; k < 8; ++k) {
    h[k] = r[k].displacement_m;
    v[k] = r[k].valid;
  }
  Pose6 cam = Pose6::Zero();
  cam << 0.0013, 0, 0.006, 0, 0, 0;
  int64_t t = 1'000'000'000;
  uint32_t frame = 0;
  for (int i = 0; i < 20; ++i) {
    t += 1'000'000;
    f.camera(i, t, true, cam);
    if (i % 2 == 0) {
      ASSERT_EQ(f.laser(++frame, t, h, v), LaserSolveStatus::kSolved);
    }
    f.update(t);
  }
  EXPECT_EQ(f.last().source, PoseSource::kLaser);
  EXPECT_NEAR(f.last().pose[0], 0.001, 1e-9);
  const double before = f.last().pose[0];
  // The laser goes (five of its frames pass): the output moves to the camera without the 0.3 mm step.
  double worst_step = 0, previous = before;
  for (int i = 20; i < 2000; ++i) {
    t += 1'000'000;
    f.camera(i, t, true, cam);
    if (auto o = f.update(t)) {
      worst_step = std::max(worst_step, std::abs(o->pose[0] - previous));
      previous = o->pose[0];
    }
  }
  EXPECT_EQ(f.last().source, PoseSource::kCamera);
  EXPECT_LT(worst_step, 0.3e-3 / 50);
  EXPECT_NEAR(f.last().pose[0], 0.0013, 1e-6);  // the offset has faded
}

}  // namespace
}  // namespace mf::sensing
