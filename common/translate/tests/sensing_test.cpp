#include "common/translate/sensing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "common/translate/sim.hpp"

namespace mf::translate {
namespace {

TEST(TranslateSensing, ViconObjectToSiAndTheZeroObjectIsOccluded) {
  mf::sensing::ViconObject o;
  std::strcpy(o.name.data(), "mover0");
  o.translation_mm[0] = 12.5;
  o.translation_mm[2] = 6.0;
  o.rotation_rad[2] = -3.0;
  mf::msg::CameraFrame m;
  to_camera_frame(o, 3, 77, 123, m);
  EXPECT_TRUE(m.valid());
  EXPECT_EQ(m.mover_id(), 3);
  EXPECT_EQ(m.frame_number(), 77u);
  EXPECT_EQ(m.stamp().measured_ns(), 123);
  EXPECT_DOUBLE_EQ(m.pose_in_global().x_m(), 0.0125);
  EXPECT_DOUBLE_EQ(m.pose_in_global().z_m(), 0.006);
  EXPECT_DOUBLE_EQ(m.pose_in_global().gamma_rad(), -3.0);
  to_camera_frame(mf::sensing::ViconObject{}, 3, 78, 124, m);
  EXPECT_FALSE(m.valid());
  EXPECT_TRUE(std::isnan(m.pose_in_global().x_m()));
}

TEST(TranslateSensing, LaserDatagramInMetresWithOffsets) {
  mf::sensing::LaserDatagram d;
  d.frame_number = 9;
  d.displacement_mm[0] = 1.5;
  d.status[3] = mf::sensing::LaserHeadStatus::kOutOfRange;
  std::array<double, 8> offsets{};
  offsets[0] = 1e-6;
  mf::msg::LaserFrame m;
  to_laser_frame(d, 0, offsets, 5, m);
  EXPECT_DOUBLE_EQ(m.displacement_m()[0], 0.0015 + 1e-6);
  EXPECT_TRUE(m.head_valid()[0]);
  EXPECT_FALSE(m.head_valid()[3]);
  EXPECT_TRUE(std::isnan(m.displacement_m()[3]));
}

TEST(TranslateSensing, FusedPoseAndSimCameraFrameRoundTrip) {
  mf::plant::CameraFrameOut f;
  f.pose << 0.01, -0.02, 0.006, 0.001, -0.002, 1.5;
  mf::sensing::ViconObject o;
  to_vicon_object(f, "mover0", o);
  EXPECT_STREQ(o.name.data(), "mover0");
  EXPECT_DOUBLE_EQ(o.translation_mm[1], -20.0);
  mf::msg::CameraFrame m;
  to_camera_frame(o, 0, 1, 1, m);
  EXPECT_NEAR(pose6(m.pose_in_global())[5], 1.5, 1e-15);
  mf::sensing::FusedPose p;
  p.valid = true;
  p.frame_number = 5;
  p.source = mf::sensing::PoseSource::kLaser;
  p.pose = pose6(m.pose_in_global());
  mf::msg::MoverPose mp;
  to_mover_pose(p, 0, 10, mp);
  EXPECT_EQ(mp.source(), mf::msg::POSE_SOURCE_LASER);
  EXPECT_EQ(mp.frame_number(), 5u);
  EXPECT_DOUBLE_EQ(mp.pose_in_global().x_m(), 0.01);
  p.valid = false;
  to_mover_pose(p, 0, 10, mp);
  EXPECT_TRUE(std::isnan(mp.pose_in_global().x_m()));
}

}  // namespace
}  // namespace mf::translate
