#include "common/sensing/laser_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "common/config/loader.hpp"
#include "common/geometry/euler.hpp"
#include "common/sensing/laser_calibration.hpp"

namespace mf::sensing {
namespace {

const mf::config::Installation& laser_installation() {
  static const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                              "/deploy/config/prototype64-laser.textproto");
  return inst;
}

struct GlobalPose {
  Eigen::Vector3d p;
  Eigen::Matrix3d r;
};

GlobalPose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-0.030, 0.030), z(0.0045, 0.0075), tilt(-0.008, 0.008), yaw(-0.08, 0.08);
  return {Eigen::Vector3d(xy(rng), xy(rng), z(rng)), mf::geometry::rotation_xyz(tilt(rng), tilt(rng), yaw(rng))};
}

void readings_of(const LaserRig& rig, const GlobalPose& g, double* h, bool* valid) {
  const auto r = expected_readings(rig, to_frame(rig, g.p, g.r));
  for (int k = 0; k < kLaserHeads; ++k) {
    h[k] = r[k].displacement_m;
    valid[k] = r[k].valid;
  }
}

double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// §5.3.2's minimum: three top heads, two on one side and one on the other.
bool allowed(const bool* valid) {
  const int top = valid[0] + valid[1] + valid[2] + valid[3], x = valid[4] + valid[5], y = valid[6] + valid[7];
  return top >= 3 && ((x == 2 && y >= 1) || (y == 2 && x >= 1));
}

TEST(LaserRig, HeadsSeeTheirPlatesAtTheReference) {
  const LaserRig rig = laser_rig(laser_installation().sensors().laser());
  const auto r = expected_readings(rig, PoseInFrame{});
  for (int k = 0; k < kLaserHeads; ++k) {
    EXPECT_TRUE(r[k].valid) << k;
    EXPECT_NEAR(r[k].displacement_m, 0, 1e-12) << "head " << k + 1 << " reads its reference distance";
  }
  EXPECT_EQ(rig.heads[0].plate, Plate::kTop);
  EXPECT_EQ(rig.heads[4].plate, Plate::kMinusX);
  EXPECT_EQ(rig.heads[6].plate, Plate::kPlusY);
}

TEST(LaserSolver, ClosedFormDisplacementsOfAPureShift) {
  // Eq. 5.1-5.3 by hand: the mover 2 mm along +x, 1 mm up: the top heads read +1 mm (closer), heads 5-6 -2 mm
  // (the -x plate moved away from them), heads 7-8 unchanged.
  const LaserRig rig = laser_rig(laser_installation().sensors().laser());
  PoseInFrame f;
  f.position_m = {0.002, 0, 0.001};
  const auto r = expected_readings(rig, f);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(r[k].displacement_m, 0.001, 1e-12);
  for (int k = 4; k < 6; ++k) EXPECT_NEAR(r[k].displacement_m, -0.002, 1e-12);
  for (int k = 6; k < 8; ++k) EXPECT_NEAR(r[k].displacement_m, 0.0, 1e-12);
}

TEST(LaserSolver, RoundTripRecoversRandomPosesToANanometre) {
  LaserRig rig = laser_rig(laser_installation().sensors().laser());
  rig.frame_to_global = mf::geometry::rotation_xyz(0.002, -0.001, 0.01);
  rig.frame_in_global_m = {0.003, -0.002, 0.006};
  std::mt19937 rng(42);
  for (int trial = 0; trial < 500; ++trial) {
    const GlobalPose g = random_pose(rng);
    double h[8];
    bool valid[8];
    readings_of(rig, g, h, valid);
    for (int k = 0; k < 8; ++k) ASSERT_TRUE(valid[k]) << "trial " << trial << " head " << k + 1;
    const auto s = solve_laser_pose(rig, h, valid);
    ASSERT_EQ(s.status, LaserSolveStatus::kSolved);
    EXPECT_LT((s.position_in_global_m - g.p).norm(), 1e-9);
    EXPECT_LT(rotation_error(s.mover_to_global, g.r), 1e-9);
  }
}

TEST(LaserSolver, EveryAllowedObstructionOfOneOrTwoHeadsStillSolves) {
  const LaserRig rig = laser_rig(laser_installation().sensors().laser());
  std::mt19937 rng(7);
  int solved = 0, refused = 0;
  for (int a = 0; a < 8; ++a) {
    for (int b = a; b < 8; ++b) {  // b == a: one head obstructed
      const GlobalPose g = random_pose(rng);
      double h[8];
      bool valid[8];
      readings_of(rig, g, h, valid);
      valid[a] = valid[b] = false;
      h[a] = h[b] = std::nan("");  // an obstructed head's value is never read
      const auto s = solve_laser_pose(rig, h, valid);
      if (allowed(valid)) {
        ASSERT_EQ(s.status, LaserSolveStatus::kSolved) << "heads " << a + 1 << ", " << b + 1;
        EXPECT_LT((s.position_in_global_m - g.p).norm(), 1e-9);
        EXPECT_LT(rotation_error(s.mover_to_global, g.r), 1e-9);
        ++solved;
      } else {
        EXPECT_NE(s.status, LaserSolveStatus::kSolved) << "heads " << a + 1 << ", " << b + 1;
        EXPECT_NE(std::string(laser_solve_status_name(s.status)).find("not solvable"), std::string::npos);
        ++refused;
      }
    }
  }
  EXPECT_EQ(solved + refused, 36);
  EXPECT_EQ(refused, 6 + 1 + 1 + 4);  // two top heads (6 pairs), both 5-6, both 7-8, one of each side (4)
}

TEST(LaserSolver, HeadNoiseGivesTable53sLaserRow) {
  const auto& inst = laser_installation();
  const LaserRig rig = laser_rig(inst.sensors().laser());
  std::mt19937 rng(1);
  const GlobalPose g{Eigen::Vector3d(0, 0, 0.006), Eigen::Matrix3d::Identity()};
  double h0[8];
  bool valid[8];
  readings_of(rig, g, h0, valid);
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sum2 = sum;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double h[8];
    for (int k = 0; k < 8; ++k) h[k] = h0[k] + std::normal_distribution<double>(0, rig.heads[k].noise_m)(rng);
    const auto s = solve_laser_pose(rig, h, valid);
    Eigen::Matrix<double, 6, 1> v;
    v << s.position_in_global_m, s.euler_in_global_rad;
    sum += v;
    sum2 += v.cwiseProduct(v);
  }
  const Eigen::Matrix<double, 6, 1> sigma = (sum2 / n - (sum / n).cwiseProduct(sum / n)).cwiseSqrt();
  const auto& t = inst.sensors().laser().noise();
  const double table[6] = {t.x_m(), t.y_m(), t.z_m(), t.alpha_rad(), t.beta_rad(), t.gamma_rad()};
  for (int a = 0; a < 6; ++a) {
    EXPECT_GT(sigma[a], table[a] / 2.5) << "axis " << a;
    EXPECT_LT(sigma[a], table[a] * 2.5) << "axis " << a;
  }
}

TEST(LaserCalibration, RecoversAPerturbedFramePoseAndZeroesTheOffsets) {
  LaserRig truth = laser_rig(laser_installation().sensors().laser());
  truth.frame_to_global = mf::geometry::rotation_xyz(0.003, -0.004, 0.007);  // a few tenths of a degree
  truth.frame_in_global_m = {0.004, -0.003, 0.0075};                          // a few mm
  // The mover at the calibration blocks: a known pose in global coordinates (Fig. 5.9).
  const GlobalPose reference{Eigen::Vector3d(0.001, -0.002, 0.0043), mf::geometry::rotation_xyz(0, 0, 0.001)};
  double h[8];
  bool valid[8];
  readings_of(truth, reference, h, valid);
  LaserRig rig = laser_rig(laser_installation().sensors().laser());  // the frame where the config says
  const auto c = calibrate_laser(rig, h, valid, reference.p, reference.r);
  EXPECT_LT((c.frame_in_global_m - truth.frame_in_global_m).norm(), 1e-6);
  EXPECT_LT(rotation_error(c.frame_to_global, truth.frame_to_global), 1e-6);
  for (double o : c.offsets_m) EXPECT_LT(std::abs(o), 1e-9);  // exact heads: nothing to move

  // A head mounted 0.2 mm off: its offset takes it onto the best fit, and obstructing another head then jumps less.
  h[4] += 0.0002;
  const auto c2 = calibrate_laser(rig, h, valid, reference.p, reference.r);
  EXPECT_GT(std::abs(c2.offsets_m[4]), 1e-5);
  apply_calibration(c2, rig);
  const auto all = solve_laser_pose(rig, h, valid);
  bool seven_out[8];
  std::copy(valid, valid + 8, seven_out);
  seven_out[6] = false;
  const auto partial = solve_laser_pose(rig, h, seven_out);
  ASSERT_EQ(partial.status, LaserSolveStatus::kSolved);
  LaserRig uncorrected = rig;
  uncorrected.offsets_m.fill(0);
  const auto partial_raw = solve_laser_pose(uncorrected, h, seven_out);
  const auto all_raw = solve_laser_pose(uncorrected, h, valid);
  EXPECT_LT((partial.position_in_global_m - all.position_in_global_m).norm(),
            0.1 * (partial_raw.position_in_global_m - all_raw.position_in_global_m).norm());

  const auto file = std::filesystem::temp_directory_path() / ("laser_cal_" + std::to_string(::getpid()) + ".json");
  save_calibration(file, c2);
  const auto back = load_calibration(file);
  EXPECT_LT((back.frame_in_global_m - c2.frame_in_global_m).norm(), 1e-12);
  EXPECT_LT(rotation_error(back.frame_to_global, c2.frame_to_global), 1e-12);
  EXPECT_NEAR(back.offsets_m[4], c2.offsets_m[4], 1e-15);
  std::filesystem::remove(file);
}

TEST(LaserCalibration, RefusesObstructedHeadsAndBrokenFiles) {
  const LaserRig rig = laser_rig(laser_installation().sensors().laser());
  double h[8] = {0};
  bool valid[8] = {true, true, true, true, true, false, true, true};
  EXPECT_THROW(calibrate_laser(rig, h, valid, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()), std::invalid_argument);
  const auto file = std::filesystem::temp_directory_path() / ("laser_bad_" + std::to_string(::getpid()) + ".json");
  { std::ofstream(file) << "{\"frame_position_in_global_m\": [0, 0]}"; }
  try {
    load_calibration(file);
    FAIL() << "a broken calibration file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos);
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace mf::sensing
