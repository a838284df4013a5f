// The real-time paths allocate nothing once running: the amplifier's fieldbus cycle (section controller and
// simulated drives), the controller's 1 kHz cycle (with the state estimator, saturating, across sections), and the planner's 1 kHz update through a ramp, a shape, and a played trajectory.
#include <gtest/gtest.h>

#include <vector>

#include "common/config/loader.hpp"
#include "common/control/from_config.hpp"
#include "common/drive/section_controller.hpp"
#include "common/drive/sim_backend.hpp"
#include "common/drive/supply.hpp"
#include "common/planner/planner.hpp"
#include "tests/support/allocation_counter.hpp"

namespace mf::testing {
namespace {

TEST(NoAllocation, AmplifierFieldbusCycle) {
  mf::drive::SimBackendParams bp;
  bp.drives = 48;
  mf::drive::SimSectionBackend backend(bp);
  mf::drive::SectionController section;
  mf::drive::SectionConfig c;
  c.coil_count = 96;
  section.configure(c);
  mf::drive::SupplyModel supply;
  std::vector<mf::drive::DriveFeedback> fb(48);
  std::vector<float> targets(96, 1.5f);
  int64_t now = 1'000'000'000;
  auto cycle = [&](uint64_t k, bool send, bool on) {
    mf::drive::SectionInputs in;
    in.now_ns = now += 500'000;
    in.new_targets = send;
    in.target_a = targets.data();
    in.target_enable = true;
    in.target_cycle = k;
    in.request_drives_on = on;
    const auto& out = section.update(in, fb.data());
    backend.cycle(out.commands.data(), fb.data());
    backend.set_bus_voltage(supply.update(mf::drive::section_supply_current_a(fb.data(), 48, 80, 1496), 0.0005));
  };
  cycle(0, false, true);
  for (uint64_t k = 1; k < 50; ++k) cycle(k, true, false);  // running: active
  size_t allocations = 0;
  {
    CountAllocations counter;
    for (uint64_t k = 50; k < 2050; ++k) cycle(k, k < 1500, false);  // 1 s of targets, then the fail-safe
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
}

TEST(NoAllocation, PlannerUpdateThroughARampAShapeAndATrajectory) {
  mf::planner::Planner p;
  mf::planner::PlannerConfig c;
  c.inline_ilc = false;
  p.configure(c);
  mf::planner::Vector6 start;
  start << -0.05, 0, 0.006, 0, 0, 0;
  p.reset(start);
  mf::planner::PlannerInputs in;
  in.pose_valid = true;
  in.measured = start;
  // Buffers made before the real-time part, as the service makes them on its command thread.
  mf::planner::ShapeRequest circle;
  circle.radius_x_m = circle.radius_y_m = 0.05;
  mf::planner::Trajectory record;
  record.position.reserve(mf::planner::Planner::record_steps(circle, c.step_s));
  record.feedforward.reserve(record.position.capacity());
  mf::planner::Trajectory traj;
  traj.position.assign(500, start);
  traj.feedforward.assign(500, mf::planner::Vector6::Zero());
  std::vector<mf::planner::Vector6> measured(500);
  mf::planner::Vector6 goal = start;
  goal[0] = 0.05;
  // Only the 1 kHz update() is counted: accepting a command (rare, an event) formats its verdict's text.
  size_t allocations = 0;
  auto run = [&](int cap, auto until) {
    CountAllocations counter;
    for (int i = 0; i < cap && !until(); ++i) p.update(in);
    allocations += counter.count();
  };
  ASSERT_TRUE(p.goal(goal, {true, false, false, false, false, false}).accepted);
  run(3000, [] { return false; });
  p.reset(start);
  ASSERT_TRUE(p.shape(circle, &record).accepted);
  run(6000, [&] { return p.mode() != mf::planner::Mode::kShape; });
  ASSERT_TRUE(p.take_recording().has_value());  // the recording filled the reserved buffer
  ASSERT_TRUE(p.play(traj, measured, 1).accepted);
  run(3000, [&] { return p.learning_update_pending(); });
  EXPECT_TRUE(p.learning_update_pending());
  EXPECT_EQ(allocations, 0u);
}


TEST(NoAllocation, ControllerCycleOnTheMagFloor) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  const auto model = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  const auto map = mf::stator::CoilMap::from_config(inst.stator());
  auto settings = mf::control::controller_settings(inst);
  settings.estimator_enabled = true;
  mf::control::Controller c;
  c.configure(settings, &model, &map);
  mf::control::ControllerInputs in;
  in.pose_valid = in.reference_valid = true;
  in.pose << -0.4, 0.1, 0.0045, 0, 0, 0;
  in.reference = in.pose;
  in.reference[2] = 0.006;
  c.update(in);
  c.enable_drives();
  ASSERT_EQ(c.enable_control(), "");
  std::vector<int> sections;
  for (const auto& sec : inst.stator().sections()) sections.push_back(static_cast<int>(sec.id()));
  size_t allocations = 0;
  int saturated = 0;
  {
    CountAllocations counter;
    for (int k = 0; k < 2000; ++k) {
      ++in.frame;
      for (int id : sections) c.set_section_report(id, mf::control::SectionReport::kActive);  // as the feedback comes
      // Across a section boundary at 0.5 m/s, with a hard z push every 100 cycles to saturate coils.
      in.pose[0] = in.reference[0] = -0.4 + 0.0005 * k;
      in.reference_velocity[0] = 0.5;
      in.feedforward[2] = k % 100 == 0 ? 300 : 0;
      const auto& out = c.update(in);
      saturated = std::max(saturated, out.allocation.saturated);
      if (out.state != mf::control::ControllerState::kActive) break;
    }
    allocations = counter.count();
  }
  EXPECT_EQ(c.output().state, mf::control::ControllerState::kActive) << mf::control::shutoff_name(c.output().shutoff);
  EXPECT_GT(saturated, 0);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace mf::testing
