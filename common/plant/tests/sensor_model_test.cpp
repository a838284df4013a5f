#include <gtest/gtest.h>

#include <cmath>

#include "common/config/loader.hpp"
#include "common/geometry/euler.hpp"
#include "common/plant/camera_model.hpp"
#include "common/plant/laser_model.hpp"
#include "common/sensing/laser_codec.hpp"
#include "common/sensing/vicon_codec.hpp"

namespace mf::plant {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

TEST(CameraModel, AOneKilohertzReaderSeesADuplicateThenASkipAtTheConfiguredRate) {
  CameraModelSettings s;
  s.late_frame_probability = 0.01;
  s.clock_error_ppm = 0;  // the camera's clock kept on the reader's: only the late frames shift the phase
  s.capture_phase_s = 0;
  CameraModel cam(s);
  // The controller reads the newest frame at mid-period, like the PLC of Fig. 4.3.
  const int cycles = 100000;
  uint32_t last = 0;
  int duplicates = 0, skips = 0, pairs = 0;
  bool previous_was_duplicate = false;
  double t = 0;
  for (int k = 0; k < cycles; ++k) {
    const double read_at = 0.0005 + 0.001 * k;
    while (t < read_at) {
      t += 1e-4;
      cam.observe(t, Vector6::Zero());
    }
    CameraFrameOut f;
    uint32_t newest = last;
    while (cam.deliver(read_at, f)) newest = f.frame_number;
    if (last != 0) {
      const uint32_t step = newest - last;
      if (step == 0) ++duplicates;
      if (step == 2) {
        ++skips;
        if (previous_was_duplicate) ++pairs;
      }
      EXPECT_LE(step, 2u);
      previous_was_duplicate = step == 0;
    }
    last = newest;
  }
  EXPECT_EQ(duplicates, skips);
  // Each skip follows its duplicate at once, unless two late frames came in a row (then one frame later).
  EXPECT_GE(pairs, skips - skips / 50);
  const double rate = static_cast<double>(pairs) / cycles;
  EXPECT_NEAR(rate, 0.01, 0.0015);
}

// A real-time plant sleeps until next_delivery_s(): it may wake early, never after a frame was due.
TEST(CameraModel, TheNextDeliveryIsNeverLaterThanTheFrameThatComesNext) {
  CameraModelSettings s;
  s.late_frame_probability = 0.05;
  CameraModel cam(s);
  double t = 0, promised = cam.next_delivery_s();
  int delivered = 0;
  for (int k = 0; k < 20000; ++k) {
    t += 1e-4;
    cam.observe(t, Vector6::Zero());
    CameraFrameOut f;
    while (cam.deliver(t, f)) {
      EXPECT_GE(f.delivery_time_s, promised - 1e-12) << "frame " << f.frame_number;
      ++delivered;
    }
    promised = cam.next_delivery_s();
    EXPECT_GT(promised, t);
  }
  EXPECT_GT(delivered, 1900);
}

TEST(CameraModel, NoiseAndDelayAreAsConfigured) {
  CameraModelSettings s;
  s.noise_sigma << 1.76e-6, 2.09e-6, 2.81e-6, 1.292e-5, 1.326e-5, 7.854e-6;  // Table 5.3, 64 coils
  CameraModel cam(s);
  Vector6 truth;
  truth << 0.01, -0.02, 0.006, 0, 0, 3.2;  // past pi: Vicon wraps it
  Vector6 sum = Vector6::Zero(), sum2 = Vector6::Zero();
  double delay = 0;
  int n = 0;
  for (int i = 1; i <= 200000; ++i) {
    const double t = i * 1e-4;
    cam.observe(t, truth);
    CameraFrameOut f;
    while (cam.deliver(t, f)) {
      Vector6 e = f.pose - truth;
      e[5] = std::remainder(e[5], 2 * M_PI);
      EXPECT_LE(std::abs(f.pose[5]), M_PI);
      sum += e;
      sum2 += e.cwiseProduct(e);
      delay += f.delivery_time_s - f.capture_time_s;
      ++n;
    }
  }
  ASSERT_GT(n, 19000);
  const Vector6 sigma = (sum2 / n - (sum / n).cwiseProduct(sum / n)).cwiseSqrt();
  for (int a = 0; a < 6; ++a) EXPECT_NEAR(sigma[a] / s.noise_sigma[a], 1.0, 0.05) << a;
  EXPECT_NEAR(delay / n, s.processing_delay_s + 0.01 * 0.7e-3, 1e-4);
}

TEST(CameraModel, OcclusionSendsViconsZeroObject) {
  CameraModelSettings s;
  CameraModel cam(s);
  cam.set_occluded(true);
  Vector6 truth = Vector6::Constant(0.1);
  cam.observe(0.01, truth);
  CameraFrameOut f;
  ASSERT_TRUE(cam.deliver(0.02, f));
  EXPECT_TRUE(f.occluded);
  EXPECT_EQ(f.pose.norm(), 0.0);
}

class LaserModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                         "/deploy/config/prototype64-laser.textproto");
    rig_ = mf::sensing::laser_rig(inst.sensors().laser());
  }
  mf::sensing::LaserRig rig_;
};

TEST_F(LaserModelTest, RayCastOfAKnownPoseIsTheClosedForm) {
  LaserModelSettings s;
  LaserModel m(rig_, s);
  // 1.5 mm up, 3 mm along -y: top heads +1.5 mm, heads 7-8 read the +y plate 3 mm farther.
  const Eigen::Vector3d p = rig_.frame_in_global_m + Eigen::Vector3d(0, -0.003, 0.0015);
  for (int i = 1; i <= 40; ++i) m.observe(i * 1e-4, p, Eigen::Matrix3d::Identity());
  mf::sensing::LaserDatagram f;
  int frames = 0;
  while (m.deliver(0.01, f)) {
    ++frames;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(f.displacement_mm[k], 1.5, 5 * rig_.heads[k].noise_m * 1e3);
    for (int k = 4; k < 6; ++k) EXPECT_NEAR(f.displacement_mm[k], 0.0, 5 * rig_.heads[k].noise_m * 1e3);
    for (int k = 6; k < 8; ++k) EXPECT_NEAR(f.displacement_mm[k], -3.0, 5 * rig_.heads[k].noise_m * 1e3);
  }
  EXPECT_EQ(frames, 2);  // 4 ms at 500 Hz
  // What leaves the simulator is the documented datagram, byte for byte.
  uint8_t buf[128];
  ASSERT_EQ(mf::sensing::encode_laser(f, buf, sizeof buf), mf::sensing::kLaserFrameBytes);
  mf::sensing::LaserDatagram back;
  ASSERT_EQ(mf::sensing::decode_laser(buf, mf::sensing::kLaserFrameBytes, back), mf::sensing::LaserDecodeError::kNone);
  EXPECT_EQ(back.frame_number, f.frame_number);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(back.displacement_mm[k], f.displacement_mm[k]);
}

TEST_F(LaserModelTest, BlockedAndOutOfRangeHeadsAreReported) {
  LaserModel m(rig_, {});
  m.set_blocked(2, true);
  // 45 mm along +x: past the side heads' +-40 mm.
  m.observe(0.002, rig_.frame_in_global_m + Eigen::Vector3d(0.045, 0, 0), Eigen::Matrix3d::Identity());
  mf::sensing::LaserDatagram f;
  ASSERT_TRUE(m.deliver(0.01, f));
  EXPECT_EQ(f.status[2], mf::sensing::LaserHeadStatus::kNoSignal);
  EXPECT_EQ(f.status[4], mf::sensing::LaserHeadStatus::kOutOfRange);
  EXPECT_EQ(f.status[5], mf::sensing::LaserHeadStatus::kOutOfRange);
  EXPECT_EQ(f.status[0], mf::sensing::LaserHeadStatus::kValid);
}

}  // namespace
}  // namespace mf::plant
