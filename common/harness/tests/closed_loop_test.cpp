// The in-process loop: it levitates and holds like the services do, follows the planner, and is deterministic.
#include <gtest/gtest.h>

#include "common/config/loader.hpp"
#include "common/harness/closed_loop.hpp"

namespace {

using mf::harness::ClosedLoop;

mf::config::Installation installation(const std::string& name) {
  return mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + name + ".textproto");
}

const mf::magnetics::HarmonicModel& model() {
  static const auto m = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  return m;
}

std::shared_ptr<const mf::plant::PlantModels> models(const mf::config::Installation& inst) {
  return mf::plant::load_plant_models(inst);
}

TEST(ClosedLoop, LiftsOffHoldsAndReachesAGoal) {
  const auto inst = installation("prototype64-camera");
  ClosedLoop loop(inst, models(inst), model());
  EXPECT_TRUE(loop.plant().truth().resting);
  ASSERT_EQ(loop.start_up(), "");
  EXPECT_FALSE(loop.plant().truth().resting);
  loop.run_for(1.0);
  loop.clear_samples();
  loop.run_for(1.0);
  double worst_xy = 0, worst_z = 0;
  for (const auto& s : loop.samples()) {
    worst_xy = std::max({worst_xy, std::abs(s.truth[0] - s.reference[0]), std::abs(s.truth[1] - s.reference[1])});
    worst_z = std::max(worst_z, std::abs(s.measured[2] - s.reference_used[2]));
  }
  EXPECT_LT(worst_xy, 0.00005);
  EXPECT_LT(worst_z, 0.00005);
  Eigen::Matrix<double, 6, 1> goal = loop.planner().output().position;
  goal[0] += 0.02;
  ASSERT_TRUE(loop.planner().goal(goal, {true, false, false, false, false, false}).accepted);
  loop.run_for(1.5);
  EXPECT_NEAR(loop.plant().truth().pose[0], 0.02, 0.0002);
  EXPECT_EQ(loop.controller().output().state, mf::control::ControllerState::kActive);
}

// ctl land: the z reference sinks at controller.landing_speed_m_per_s until the mover rests, then 0 A. It touches
// down at landing speed, not after a free fall through the 1.7 mm gap (at 0.18 m/s), and x, y stay where they were.
TEST(ClosedLoop, ALandingSetsTheMoverDownGentlyThenLeavesTheDrivesOnAtZeroAmps) {
  const auto inst = installation("prototype64-camera");
  ClosedLoop loop(inst, models(inst), model());
  ASSERT_EQ(loop.start_up(), "");
  loop.run_for(1.0);
  const double x0 = loop.plant().truth().pose[0];
  ASSERT_EQ(loop.controller().land(), "");
  EXPECT_TRUE(loop.controller().landing());
  double touchdown_speed = 0;
  bool touched = false;
  for (int i = 0; i < 2000 && loop.controller().output().state == mf::control::ControllerState::kActive; ++i) {
    const double vz = loop.plant().truth().velocity[2];
    loop.run_for(0.001);
    if (!touched && loop.plant().truth().resting) {
      touched = true;
      touchdown_speed = std::abs(vz);
    }
  }
  EXPECT_EQ(loop.controller().output().state, mf::control::ControllerState::kDrivesEnabled);
  EXPECT_FALSE(loop.controller().landing());
  loop.run_for(0.3);
  EXPECT_TRUE(loop.plant().truth().resting);
  EXPECT_TRUE(touched);
  EXPECT_LT(touchdown_speed, 0.03) << "a drop through the whole gap lands at about 0.18 m/s";
  EXPECT_NEAR(loop.plant().truth().pose[0], x0, 0.001);
  EXPECT_EQ(loop.controller().output().max_abs_current_a, 0);
  EXPECT_EQ(loop.controller().land(), "") << "nothing levitates: nothing to land";
}

TEST(ClosedLoop, SameSeedSameRunOtherSeedOtherNoise) {
  const auto inst = installation("prototype64-camera");
  const auto m = models(inst);
  auto run = [&](uint64_t seed) {
    mf::harness::ClosedLoopOptions o;
    o.seed = seed;
    o.run_self_test = false;
    ClosedLoop loop(inst, m, model(), o);
    EXPECT_EQ(loop.start_up(), "");
    loop.run_for(0.3);
    return loop.samples();
  };
  const auto a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].truth, b[i].truth) << "sample " << i;
  EXPECT_NE(a.back().measured, c.back().measured);
}

TEST(ClosedLoop, CountsAScrapeOfTheCoverSheetAndItsEnd) {
  const auto inst = installation("prototype64-camera");
  mf::harness::ClosedLoopOptions o;
  o.run_self_test = false;
  ClosedLoop loop(inst, models(inst), model(), o);
  ASSERT_EQ(loop.start_up(), "");
  loop.run_for(0.5);
  loop.clear_contacts();
  loop.run_for(0.2);
  EXPECT_EQ(loop.contacts().touches, 0);
  // At the 6 mm gap the 1 mm sheet under the magnets is 1.7 mm over the 1.8 mm cover sheet on its 1.5 mm bobbin
  // gap, less where the prototype's measured coils stand higher than the map the controller holds the gap to.
  EXPECT_GT(loop.contacts().min_clearance_m, 0.001);
  EXPECT_LT(loop.contacts().min_clearance_m, 0.006 - 0.001 - 0.0015 - 0.0018 + 1e-4);
  loop.plant().push((Eigen::Matrix<double, 6, 1>() << 0, 0, -0.4, 0, 0, 0).finished());
  loop.run_for(1.0);
  const auto& c = loop.contacts();
  EXPECT_GE(c.touches, 1);
  EXPECT_GT(c.total_s, 0.0);
  EXPECT_GE(c.longest_s, 0.001);
  EXPECT_LE(c.longest_s, c.total_s);
  EXPECT_LT(c.min_clearance_m, 2e-5);
  EXPECT_EQ(c.ongoing_s, 0.0) << "the z loop lifts it off again";
  EXPECT_EQ(loop.controller().output().state, mf::control::ControllerState::kActive);
}

TEST(ClosedLoop, LevitatesWithTheLasers) {
  const auto inst = installation("prototype64-laser");
  mf::harness::ClosedLoopOptions o;
  o.run_self_test = false;
  ClosedLoop loop(inst, models(inst), model(), o);
  ASSERT_EQ(loop.start_up(), "");
  loop.run_for(0.5);
  EXPECT_NEAR(loop.plant().truth().pose[2], inst.controller().levitation_height_m(), 0.0002);
}

}  // namespace
