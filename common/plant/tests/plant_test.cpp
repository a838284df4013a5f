#include "common/plant/plant.hpp"

#include <gtest/gtest.h>

#include "common/config/loader.hpp"
#include "common/control/allocation.hpp"
#include "common/geometry/euler.hpp"
#include "common/magnetics/wrench_matrix.hpp"
#include "common/plant/from_config.hpp"

namespace mf::plant {
namespace {

mf::config::Installation installation(const std::string& name) {
  return mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + name + ".textproto");
}

const PlantModels& models() {
  static const auto m = load_plant_models(installation("prototype64-camera"));
  return *m;
}

class PlantTest : public ::testing::Test {
 protected:
  void SetUp() override {
    inst_ = installation("prototype64-camera");
    plant_ = make_plant(inst_, models(), 1);
  }
  void run(double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / plant_->settings().step_s));
    for (int i = 0; i < steps; ++i) plant_->step();
  }
  // The currents in the 36 coils around (x, y) that make `wrench` (mover axes) in the ground truth at `pose`.
  void energise_for(const Vector6& pose, const Vector6& wrench) {
    mf::magnetics::CoilSet set;
    std::vector<int> index;
    const auto& pos = plant_->parts().true_coil_positions;
    for (int k = 0; k < static_cast<int>(pos.size()) && set.count < 36; ++k) {
      if (std::abs(pos[k].x() - pose[0]) < 0.2032 && std::abs(pos[k].y() - pose[1]) < 0.2032) {
        set.position_in_global.col(set.count++) = pos[k];
        index.push_back(k);
      }
    }
    mf::magnetics::MoverPoseInGlobal p;
    p.position_m = pose.head<3>();
    p.alpha_rad = pose[3];
    p.beta_rad = pose[4];
    p.gamma_rad = pose[5];
    mf::magnetics::WrenchMatrix g;
    mf::magnetics::table_wrench_matrix(models().table, p, set, g);
    std::array<bool, 36> use{};
    use.fill(true);
    mf::control::CurrentVector i;
    ASSERT_TRUE(mf::control::WrenchAllocator::pseudo_inverse_solve(g, use, set.count, wrench, i));
    for (int c = 0; c < set.count; ++c) plant_->set_coil_current(index[c], i[c]);
  }
  mf::config::Installation inst_;
  std::unique_ptr<Plant> plant_;
};

TEST_F(PlantTest, StartsRestingOnTheCoverSheet) {
  inst_.mutable_stator()->set_true_position_tolerance_m(0);  // a level stator: the rest height is exact
  plant_ = make_plant(inst_, models(), 1);
  run(0.2);
  const auto& t = plant_->truth();
  EXPECT_TRUE(t.resting);
  // 1.5 mm bobbin gap + 1.8 mm cover + 1 mm bottom sheet above the winding (§6.4), within the springs' microns.
  EXPECT_NEAR(t.pose[2] - plant_->parts().surface.coil_top_at(0, 0), 0.0043, 2e-5);
  EXPECT_LT(t.velocity.head<3>().norm(), 1e-5);
}

TEST_F(PlantTest, FreeFallFromSixMillimetresLandsAndRests) {
  Vector6 pose;
  pose << 0.01, -0.02, plant_->parts().surface.coil_top_at(0.01, -0.02) + 0.006 + 0.0043, 0, 0, 0.3;
  plant_->place(pose);
  double lowest = 1;
  for (int i = 0; i < 5000; ++i) {  // 0.5 s
    plant_->step();
    lowest = std::min(lowest, plant_->truth().clearance_m);
  }
  const auto& t = plant_->truth();
  EXPECT_TRUE(t.resting);
  EXPECT_GT(lowest, -1e-4);  // never through the stator
  EXPECT_NEAR(t.clearance_m, 0, 2e-5);
  EXPECT_LT(t.velocity.head<3>().norm(), 1e-4);
  EXPECT_NEAR(t.pose[0], 0.01, 1e-3);  // friction held it where it landed
}

TEST_F(PlantTest, BalancedCurrentsHoverItWithinAHundredthOfAMillimetre) {
  Vector6 pose;
  pose << 0.004, -0.003, plant_->parts().surface.coil_top_at(0, 0) + 0.006, 0, 0, 0.05;
  plant_->place(pose);
  Vector6 weight = Vector6::Zero();
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(0, 0, 0.05);
  weight.head<3>() = r.transpose() * Eigen::Vector3d(0, 0, plant_->settings().body.mass_kg * 9.81);
  energise_for(pose, weight);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {  // 1 s
    plant_->step();
    worst = std::max(worst, (plant_->truth().pose.head<3>() - pose.head<3>()).norm());
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_FALSE(plant_->truth().resting);
}

TEST_F(PlantTest, CoilsPushingUpLiftItOffAndItLandsWhenTheyStop) {
  Vector6 pose = plant_->truth().pose;
  Vector6 push = Vector6::Zero();
  push[2] = 1.3 * plant_->settings().body.mass_kg * 9.81;
  energise_for(pose, push);
  run(0.02);
  EXPECT_FALSE(plant_->truth().resting);
  EXPECT_GT(plant_->truth().pose[2], pose[2] + 2e-4);
  for (int k = 0; k < plant_->coil_count(); ++k) plant_->set_coil_current(k, 0);
  run(0.3);
  EXPECT_TRUE(plant_->truth().resting);
  EXPECT_GT(plant_->truth().clearance_m, -1e-4);
}

TEST_F(PlantTest, EnergyIsConservedWithDampingAndContactOff) {
  PlantSettings s = plant_settings(inst_);
  s.contact_enabled = false;
  s.eddy_damping_enabled = false;
  Plant p(s, plant_parts(inst_, models(), 1));
  Vector6 pose;
  pose << 0, 0, 0.5, 0.01, 0.02, 0.3;
  p.place(pose);
  Vector6 dv;
  dv << 0.2, -0.1, 3.0, 1.5, -2.0, 4.0;
  p.push(dv);
  const double e0 = p.body().energy();
  for (int i = 0; i < 100000; ++i) p.step();  // 10 s
  EXPECT_LT(std::abs(p.body().energy() - e0) / std::abs(e0), 1e-6);
}

TEST_F(PlantTest, DampingDragIsLinearInSpeedAndFromTheField) {
  Vector6 pose;
  pose << 0, 0, plant_->parts().surface.coil_top_at(0, 0) + 0.006, 0, 0, 0;
  auto drag_at = [&](double vx) {
    plant_->place(pose);
    Vector6 dv = Vector6::Zero();
    dv[0] = vx;
    plant_->push(dv);
    return plant_->damping_wrench(plant_->body().state()).force_in_global.x();
  };
  const double f05 = drag_at(0.5), f1 = drag_at(1.0);
  EXPECT_LT(f1, 0);
  EXPECT_NEAR(f1 / f05, 2.0, 1e-9);  // thin-sheet limit: F = -c v
  const auto& d = *models().damping;
  // Shrinks with the gap, grows with the sheet: c_z = sigma d Integral(Bz^2).
  EXPECT_LT(d.vertical_coefficient(0.004), d.vertical_coefficient(0.002));
  EXPECT_NEAR(d.vertical_coefficient(0.003), d.sigma_d() * d.moments_at(0.003).bz2, 1e-9);
  EXPECT_GT(d.vertical_coefficient(0.003, 0.01, 0), d.vertical_coefficient(0.003));  // tilt raises it
  std::printf("prototype eddy drag at 6 mm: %.1f N at 0.5 m/s, %.1f N at 1 m/s (c_x %.1f N s/m)\n", -f05, -f1, -f1);
}

TEST(PlantMagFloor, ThousandMillimetresPerSecondNeedsTwiceTheForceOfFiveHundred) {
  const auto inst = installation("magfloor-camera");
  const auto m = load_plant_models(inst);
  auto plant = make_plant(inst, *m, 1);
  Vector6 pose;
  pose << 0.3, 0.2, plant->parts().surface.coil_top_at(0.3, 0.2) + 0.006, 0, 0, 0;
  auto drag = [&](double v) {
    plant->place(pose);
    Vector6 dv = Vector6::Zero();
    dv[0] = v;
    plant->push(dv);
    return -plant->damping_wrench(plant->body().state()).force_in_global.x();
  };
  const double d500 = drag(0.5), d1000 = drag(1.0);
  EXPECT_GT(d1000, 1.9 * d500);
  EXPECT_GT(d500, 1.0);  // newtons: it is there
  std::printf("MagFloor eddy drag at 6 mm: %.1f N at 500 mm/s, %.1f N at 1000 mm/s\n", d500, d1000);
}

}  // namespace
}  // namespace mf::plant
