// The real-time paths allocate nothing once running: the amplifier's fieldbus cycle (section controller, simulated
// drives, supply, feedback schedule, the feedback sample), the controller's 1 kHz cycle (with the state estimator,
// saturating, across sections), the planner's 1 kHz update through a ramp, a shape and a played trajectory, pose
// fusion, the translation of every 1 kHz sample, and DDS's write and take on a loop's thread. The counter sees
// every allocation that reaches the C heap (malloc and its kin), a test below shows it does.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Dense>

#include "coilsPubSubTypes.h"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/drive/feedback_schedule.hpp"
#include "common/sensing/pose_fusion.hpp"
#include "common/translate/amplifier.hpp"
#include "common/translate/controller.hpp"
#include "common/translate/planner.hpp"
#include "common/translate/sensing.hpp"
#include "posePubSubTypes.h"
#include "tests/support/process.hpp"

#include "common/config/loader.hpp"
#include "common/control/from_config.hpp"
#include "common/drive/section_controller.hpp"
#include "common/drive/sim_backend.hpp"
#include "common/drive/supply.hpp"
#include "common/planner/planner.hpp"
#include "tests/support/allocation_counter.hpp"

namespace mf::testing {
namespace {

TEST(AllocationCounter, SeesAnEigenDynamicTemporaryAStringAndCalloc) {
  size_t eigen = 0, text = 0, c = 0;
  {
    CountAllocations counter;
    const Eigen::VectorXd v = Eigen::VectorXd::Ones(64) * 2.0;  // a dynamic temporary: Eigen's aligned_malloc
    eigen = counter.count();
    EXPECT_DOUBLE_EQ(v.sum(), 128);
  }
  {
    CountAllocations counter;
    const std::string s(100, 'x');  // operator new
    text = counter.count();
    EXPECT_EQ(s.size(), 100u);
  }
  {
    CountAllocations counter;
    void* volatile p = std::calloc(4, 16);  // volatile: not elided with its free
    c = counter.count();
    std::free(p);
  }
  EXPECT_GE(eigen, 1u);
  EXPECT_GE(text, 1u);
  EXPECT_EQ(c, 1u);
}

// The amplifier service's fieldbus cycle, as services/amplifier/main.cpp runs it.
TEST(NoAllocation, AmplifierFieldbusCycle) {
  mf::drive::SimBackendParams bp;
  bp.drives = 48;
  mf::drive::SimSectionBackend backend(bp);
  mf::drive::SectionController section;
  mf::drive::SectionConfig c;
  c.coil_count = 96;
  section.configure(c);
  mf::drive::SupplyModel supply;
  mf::drive::FeedbackSchedule schedule;
  mf::msg::CoilFeedback feedback;
  std::vector<mf::drive::DriveFeedback> fb(48);
  std::vector<float> targets(96, 1.5f);
  int64_t now = 1'000'000'000;
  uint64_t cycle_number = 0;
  int published = 0;
  bool reached_active = false;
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
    const double own = mf::drive::section_supply_current_a(fb.data(), 48, 80, 1496);
    backend.set_bus_voltage(supply.update(own, 0.0005));
    const auto d = schedule.next(++cycle_number, in.now_ns, out, fb.data(), 48, 1496);
    if (d.publish) {
      mf::translate::to_coil_feedback(c, out, fb.data(), cycle_number, in.now_ns, in.now_ns, own, d.report, feedback);
      ++published;
    }
    reached_active = reached_active || out.state == mf::drive::SectionState::kActive;
  };
  cycle(0, false, true);
  for (uint64_t k = 1; k < 50; ++k) cycle(k, true, false);
  ASSERT_TRUE(reached_active) << "the section never followed its targets";
  size_t allocations = 0;
  {
    CountAllocations counter;
    for (uint64_t k = 50; k < 2050; ++k) cycle(k, k < 1500, false);  // 1 s of targets, then the fail-safe
    allocations = counter.count();
  }
  EXPECT_GT(published, 700);
  EXPECT_EQ(allocations, 0u);
}

TEST(NoAllocation, PoseFusionAndTheTranslationOfEveryStream) {
  mf::sensing::PoseFusion fusion;
  fusion.configure({});
  mf::control::ControllerInputs cin;
  mf::control::ControllerOutputs cout_;
  mf::planner::PlannerInputs pin;
  mf::planner::PlannerOutput pout;
  mf::sensing::ViconObject object{};
  object.translation_mm[2] = 6.0;
  mf::msg::CameraFrame camera;
  mf::msg::MoverPose pose;
  mf::msg::Reference reference;
  mf::msg::CoilTargets targets;
  mf::msg::ControllerStatus status;
  mf::msg::ControllerState state;
  mf::msg::CoilFeedback feedback;
  feedback.state(mf::msg::SECTION_ACTIVE);
  mf::control::SectionCommand section{0, true, true};
  int fused = 0;
  auto cycle = [&](uint32_t k) {
    const int64_t now = 1'000'000'000 + static_cast<int64_t>(k) * 1'000'000;
    mf::translate::to_camera_frame(object, 0, k, now, camera);
    fusion.camera(camera.frame_number(), camera.stamp().measured_ns(), camera.valid(),
                  mf::translate::pose6(camera.pose_in_global()));
    if (const auto f = fusion.update(now)) {
      mf::translate::to_mover_pose(*f, 0, now, pose);
      ++fused;
    }
    mf::translate::pose_input(pose, cin);
    mf::translate::pose_input(pose, pin);
    mf::translate::to_reference(pout, now, reference);
    mf::translate::reference_input(reference, cin);
    mf::translate::section_report(feedback);
    mf::translate::to_coil_targets(cout_, section, 64, 0, now, now, targets);
    mf::translate::to_controller_status(cout_, 0, false, {now, 1000, 0}, now, status);
    mf::translate::to_controller_state(mf::translate::controller_state_view(cout_, true), 0, now, now, state);
  };
  for (uint32_t k = 1; k < 20; ++k) cycle(k);
  size_t allocations = 0;
  {
    CountAllocations counter;
    for (uint32_t k = 20; k < 2020; ++k) cycle(k);
    allocations = counter.count();
  }
  EXPECT_GT(fused, 1900);
  EXPECT_EQ(allocations, 0u);
}

// A loop's own DDS calls: write a 1 kHz stream and take one, over shared memory to a peer process that echoes it
// (mf-dds-peer), with the services' profiles. What Fast DDS's receive thread allocates is not the loop's. Taking
// allocates nothing. Writing does, inside Fast DDS: its shared-memory transport makes a handle for every message
// it sends (SharedMemManager::Segment::alloc_buffer's std::make_shared and its list of allocated buffers, in 2.9
// as in upstream's current code); the bound holds that to the transport's own and nothing of ours.
constexpr double kSharedMemorySendAllocations = 3;

TEST(NoAllocation, DdsTakeOnTheLoopsThreadAndWriteBoundToTheTransportsHandle) {
  const auto domain = std::to_string(test_domain_id());
  Process echo({test_bin_path("mf-dds-peer"), "echo", domain});
  ASSERT_TRUE(echo.wait_for_output("echo ready", std::chrono::seconds(20))) << echo.output();
  mf::dds::ParticipantOptions o;
  o.domain_id = test_domain_id();
  o.name = "test/no-allocation";
  mf::dds::Participant participant(o);
  mf::dds::Writer<mf::msg::MoverPosePubSubType> writer(participant, mf::dds::kPoseTopic);
  std::string echo_name = std::string(mf::dds::kPoseTopic.name) + "/echo";
  const mf::dds::TopicSpec echo_spec{echo_name, mf::dds::kPoseTopic.writer_profile, mf::dds::kPoseTopic.reader_profile,
                                     true, 0};
  mf::dds::Reader<mf::msg::MoverPosePubSubType> reader(participant, echo_spec);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  mf::msg::MoverPose out, in;
  out.mover_id(0);
  out.valid(true);
  int received = 0;
  auto cycle = [&](uint32_t k) {
    out.frame_number(k);
    writer.write(out);
    while (reader.take(in)) ++received;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // not counted: the loop's sleep is the kernel's
  };
  for (uint32_t k = 1; k < 500 && received < 100; ++k) cycle(k);  // warm-up: matched, buffers grown
  ASSERT_GT(received, 50) << echo.output();
  received = 0;
  size_t take_allocations = 0, write_allocations = 0;
  int writes_above_bound = 0;
  constexpr int kCycles = 1000;
  for (uint32_t k = 500; k < 500 + kCycles; ++k) {
    out.frame_number(k);
    {
      CountAllocations counter;
      writer.write(out);
      write_allocations += counter.count();
      if (static_cast<double>(counter.count()) > kSharedMemorySendAllocations) ++writes_above_bound;
    }
    // Each echo is waited for (up to 20 ms, not counted: the wait is the kernel's), so a busy host only slows it.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    bool echoed = false;
    while (!echoed && std::chrono::steady_clock::now() < give_up) {
      {
        CountAllocations counter;
        while (reader.take(in)) echoed |= in.frame_number() == k;
        take_allocations += counter.count();
      }
      if (!echoed) reader.wait_for_data(std::chrono::milliseconds(2));
    }
    received += echoed ? 1 : 0;
  }
  EXPECT_GT(received, kCycles * 9 / 10);  // best effort, but each one waited for
  EXPECT_EQ(take_allocations, 0u);
  // Now and then a write allocates more inside the transport (CI saw 3002 allocations in 1000 writes).
  EXPECT_LE(writes_above_bound, kCycles / 100);
  EXPECT_LE(static_cast<double>(write_allocations) / kCycles, kSharedMemorySendAllocations + 0.05);
  std::printf("allocations per write over shared memory: %.3f (Fast DDS's transport), %d writes above %.0f, per take: "
              "%.2f\n",
              static_cast<double>(write_allocations) / kCycles, writes_above_bound, kSharedMemorySendAllocations,
              static_cast<double>(take_allocations) / kCycles);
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
