// The planner as a process: mf/reference at 1 kHz, goals and shapes from magfloorctl, refusals with reasons,
// recording, playing and learning trajectory files, its state on mf/planner/state.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <deque>
#include <regex>
#include <thread>

#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/planner/trajectory.hpp"
#include "controllerPubSubTypes.h"
#include "posePubSubTypes.h"
#include "referencePubSubTypes.h"
#include "tests/support/ctl.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

CtlResult ctl(std::vector<std::string> args) { return run_ctl(std::move(args), 5, 20s); }

class PlannerService : public ::testing::Test {
 protected:
  void SetUp() override {
    planner_ = std::make_unique<Process>(std::vector<std::string>{
        bin_path("magfloor-planner"), "--installation", "prototype64-camera", "--domain", std::to_string(test_domain_id())});
    mf::dds::ParticipantOptions o;
    o.domain_id = test_domain_id();
    o.name = "test/planner";
    participant_ = std::make_unique<mf::dds::Participant>(o);
    references_ = std::make_unique<mf::dds::Reader<mf::msg::ReferencePubSubType>>(*participant_, mf::dds::kReferenceTopic);
    // A stand-in controller, its mover levitating: the planner moves only a levitating mover.
    controller_ = std::make_unique<mf::dds::Writer<mf::msg::ControllerStatePubSubType>>(*participant_, mf::dds::kControllerStateTopic);
    set_controller(mf::msg::CONTROLLER_ACTIVE, mf::msg::SHUTOFF_NONE, true);
    ASSERT_TRUE(next_reference(10s)) << planner_->output();
  }
  void set_controller(uint8_t state, uint8_t shutoff, bool levitating) {
    mf::msg::ControllerState c;
    c.mover_id(0);
    c.state(state);
    c.shutoff_reason(shutoff);
    c.shutoff_section(-1);
    c.levitating(levitating);
    controller_->write(c);
  }
  void TearDown() override {
    stop_poses_ = true;
    if (pose_thread_.joinable()) pose_thread_.join();
    planner_->signal(SIGTERM);
    const int status = planner_->wait(10s);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << planner_->output();
    references_.reset();
    controller_.reset();
    participant_.reset();
    clean_dds_shared_memory();
  }
  bool next_reference(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (references_->wait_for_data(20ms) && references_->take(last_, &last_info_)) return true;
    }
    return false;
  }
  // Reads references until `pred` holds; false on timeout.
  template <class Pred>
  bool until(Pred pred, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end)
      if (next_reference(100ms) && pred(last_)) return true;
    return false;
  }
  // A stand-in plant: the pose is the reference 7 steps late, sent every millisecond as pose-fusion does. (Sent once
  // per reference it came at 50 Hz at rest, and the planner holds a pose fresh for 20 ms: a `learn` that fell
  // between two of them was refused.)
  void start_poses() {
    pose_thread_ = std::thread([this] {
      mf::dds::Writer<mf::msg::MoverPosePubSubType> poses(*participant_, mf::dds::kPoseTopic);
      mf::dds::Reader<mf::msg::ReferencePubSubType> refs(*participant_, mf::dds::kReferenceTopic);
      std::deque<mf::msg::Pose6> delay;
      mf::msg::Reference r;
      mf::msg::MoverPose p;
      p.mover_id(0);
      p.valid(true);
      p.source(mf::msg::POSE_SOURCE_CAMERA);
      uint32_t frame = 0;
      while (!stop_poses_) {
        if (refs.wait_for_data(1ms) && refs.take_latest(r)) {
          delay.push_back(r.position_in_global());
          if (delay.size() > 8) delay.pop_front();
        }
        if (delay.size() < 8) continue;
        p.pose_in_global(delay.front());
        p.frame_number(++frame);
        // Counted once the planner's reader has matched, so that a count is a pose the planner was sent.
        if (poses.write(p) && poses.matched() > 0) ++poses_sent_;
      }
    });
  }
  // Until the stand-in plant has sent the planner `n` poses.
  bool wait_for_poses(int n, std::chrono::milliseconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (poses_sent_ < n) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(5ms);
    }
    return true;
  }

  std::unique_ptr<Process> planner_;
  std::unique_ptr<mf::dds::Participant> participant_;
  std::unique_ptr<mf::dds::Reader<mf::msg::ReferencePubSubType>> references_;
  std::unique_ptr<mf::dds::Writer<mf::msg::ControllerStatePubSubType>> controller_;
  mf::msg::Reference last_;
  eprosima::fastdds::dds::SampleInfo last_info_;  // its writer's sequence number: what was published, lost or not
  std::thread pose_thread_;
  std::atomic<bool> stop_poses_{false};
  std::atomic<int> poses_sent_{0};
};

// It steps at 1 kHz; while the reference holds still it is published every 20 ms, while it moves every step.
TEST_F(PlannerService, StepsAt1kHzFromTheRestingPlaceAtLevitationHeightAndPublishesEveryStepOnlyWhileMoving) {
  EXPECT_DOUBLE_EQ(last_.position_in_global().z_m(), 0.006);
  EXPECT_DOUBLE_EQ(last_.position_in_global().x_m(), 0.0);
  // Counted by the writer's sequence numbers: what the planner published, whether or not this reader, a
  // normal-priority thread on a busy host, took every sample.
  uint64_t steps = 0, published = 0;
  auto count_for = [&](std::chrono::milliseconds span) {
    const bool first_came = next_reference(1s);
    const uint64_t first_step = last_.step(), first_sequence = last_info_.sample_identity.sequence_number().to64long();
    const auto until = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < until) next_reference(50ms);
    steps = first_came ? last_.step() - first_step : 0;
    published = first_came ? last_info_.sample_identity.sequence_number().to64long() - first_sequence : 0;
  };
  count_for(1s);
  EXPECT_GT(steps, 900u);
  EXPECT_LT(steps, 1150u);
  EXPECT_GT(published, 40u);  // holding: 50 a second
  EXPECT_LT(published, 60u);
  ASSERT_EQ(ctl({"shape", "circle", "r=30mm", "v=100mm/s"}).exit_code, 0);
  count_for(500ms);
  EXPECT_GT(steps, 400u);
  // Moving: every step (the first sample taken may still be the last one held, up to 20 steps before).
  EXPECT_LE(published, steps);
  EXPECT_GE(published + 20, steps);
}

TEST_F(PlannerService, GoalsMoveItAndGoalsOffTheStatorAreRefused) {
  const auto ok = ctl({"goal", "x=20mm", "y=-10mm"});
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(until([](const auto& r) { return r.position_in_global().x_m() == 0.02 && r.position_in_global().y_m() == -0.01; }, 5s));
  const auto refused = ctl({"goal", "x=200mm"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("past the stator's edge"), std::string::npos) << refused.output;
  ASSERT_TRUE(next_reference(1s));
  EXPECT_EQ(last_.position_in_global().x_m(), 0.02);
  const auto no_unit = ctl({"goal", "x=20"});
  EXPECT_EQ(no_unit.exit_code, 2);
  EXPECT_NE(no_unit.output.find("give a unit"), std::string::npos);
  // A quarter turn here: the coils cannot hold the mover past about 40 deg (issue 26, the README's old example);
  // refused before it moves, with where and why, and the nearest site where the turn holds (§6.4).
  const auto turn = ctl({"goal", "x=10mm", "yaw=90deg"});
  EXPECT_EQ(turn.exit_code, 1) << turn.output;
  EXPECT_NE(turn.output.find("the coils cannot hold the mover on the way"), std::string::npos) << turn.output;
  EXPECT_NE(turn.output.find("the same turn holds at x"), std::string::npos) << turn.output;
  ASSERT_TRUE(next_reference(1s));
  EXPECT_EQ(last_.position_in_global().x_m(), 0.02) << "a refused goal does not move the reference";
}

// Shapes and trajectory files are checked all along before they move, as goals are: a quarter turn at x = 10 mm
// written as a file, and a 40 mm circle at 40 deg of yaw, which holds where it starts and not on its diagonals.
TEST_F(PlannerService, ShapesAndTrajectoryFilesTheCoilsCannotHoldAreRefusedBeforeTheyMove) {
  const std::string file = "/tmp/mf_planner_turn_" + std::to_string(test_domain_id()) + ".txt";
  mf::planner::Trajectory turn;
  for (int k = 0; k <= 1200; ++k) {
    mf::planner::Vector6 p;
    p << 0.010, 0, 0.006, 0, 0, 1.308996939 * k * 1e-3;  // 75 deg/s
    turn.position.push_back(p);
  }
  turn.feedforward.assign(turn.size(), mf::planner::Vector6::Zero());
  mf::planner::write_trajectory(file, turn);
  const auto play = ctl({"play", file});
  EXPECT_EQ(play.exit_code, 1) << play.output;
  EXPECT_NE(play.output.find("the coils cannot hold the mover on the way of " + file + ": at x 10.0 mm"),
            std::string::npos) << play.output;
  std::filesystem::remove(file);

  ASSERT_EQ(ctl({"goal", "x=-40mm"}).exit_code, 0);
  ASSERT_TRUE(until([](const auto& r) { return r.position_in_global().x_m() == -0.04; }, 5s));
  const auto yaw = ctl({"goal", "yaw=40deg"});
  ASSERT_EQ(yaw.exit_code, 0) << yaw.output;
  ASSERT_TRUE(until([](const auto& r) { return std::abs(r.position_in_global().gamma_rad() - 0.6981317) < 1e-6; }, 5s));
  const auto circle = ctl({"shape", "circle", "r=40mm", "v=100mm/s"});
  EXPECT_EQ(circle.exit_code, 1) << circle.output;
  EXPECT_NE(circle.output.find("the coils cannot hold the mover on this circle: at x"), std::string::npos) << circle.output;
  ASSERT_TRUE(next_reference(1s));
  EXPECT_EQ(last_.position_in_global().x_m(), -0.04) << "a refused shape does not move the reference";
  // A small circle below, toward the diagonal, is refused with the nearest centre where it holds (the approach from
  // here included), and that one is accepted.
  const auto diagonal = ctl({"shape", "circle", "r=5mm", "cx=-40mm", "cy=-12mm", "v=50mm/s"});
  EXPECT_EQ(diagonal.exit_code, 1) << diagonal.output;
  std::printf("%s", diagonal.output.c_str());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(diagonal.output, m, std::regex("the same circle holds centred at x (-?[0-9.]+) mm, y (-?[0-9.]+) mm")))
      << diagonal.output;
  const auto moved = ctl({"shape", "circle", "r=5mm", "cx=" + m[1].str() + "mm", "cy=" + m[2].str() + "mm", "v=50mm/s"});
  EXPECT_EQ(moved.exit_code, 0) << "the suggested centre: " << moved.output;
  ASSERT_EQ(ctl({"stop"}).exit_code, 0);
  const auto align = ctl({"goal", "yaw=0deg"});
  ASSERT_EQ(align.exit_code, 0) << align.output;
  ASSERT_TRUE(until([](const auto& r) { return r.position_in_global().gamma_rad() == 0; }, 5s));
  const auto aligned = ctl({"shape", "circle", "r=40mm", "v=100mm/s"});
  EXPECT_EQ(aligned.exit_code, 0) << "the same circle at yaw 0 holds all around: " << aligned.output;
}

TEST_F(PlannerService, RefusesMotionWhileTheMoverDoesNotLevitateAndStopsARunWhenItShutsOff) {
  set_controller(mf::msg::CONTROLLER_SHUT_OFF, mf::msg::SHUTOFF_POSE_STALE, false);
  std::this_thread::sleep_for(200ms);
  const auto refused = ctl({"goal", "x=10mm"});
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("not levitating: its controller shut off (pose not updated"), std::string::npos)
      << refused.output << planner_->output();
  EXPECT_NE(refused.output.find("ctl reset, then ctl enable"), std::string::npos) << refused.output;
  set_controller(mf::msg::CONTROLLER_ACTIVE, mf::msg::SHUTOFF_NONE, true);
  std::this_thread::sleep_for(200ms);
  ASSERT_EQ(ctl({"goal", "x=100mm"}).exit_code, 0);
  ASSERT_TRUE(until([](const auto& r) { return r.position_in_global().x_m() > 0.01; }, 3s));
  set_controller(mf::msg::CONTROLLER_SHUT_OFF, mf::msg::SHUTOFF_XY_ERROR, false);  // under the run
  std::this_thread::sleep_for(1s);
  ASSERT_TRUE(next_reference(1s));
  EXPECT_LT(last_.position_in_global().x_m(), 0.09) << "the run went on to its goal under a shut-off controller";
  EXPECT_DOUBLE_EQ(last_.velocity_in_global().x(), 0.0);
}

TEST_F(PlannerService, ParametersChangeWithinTheirBoundsOnly) {
  const auto refused = ctl({"set", "planner.max_speed_m_per_s", "9"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("value 9 m/s is above the maximum 5 m/s"), std::string::npos) << refused.output;
  const auto ok = ctl({"set", "planner.max_speed_m_per_s", "0.05"});
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  const auto got = ctl({"get", "planner.max_speed_m_per_s"});
  ASSERT_EQ(got.exit_code, 0) << got.output;
  EXPECT_NE(got.output.find("planner.max_speed_m_per_s = 0.05 m/s (max 5 m/s"), std::string::npos) << got.output;
  EXPECT_NE(got.output.find("(running)"), std::string::npos) << got.output;
  ASSERT_EQ(ctl({"goal", "x=100mm"}).exit_code, 0);
  double top = 0;
  until([&](const auto& r) {
    top = std::max(top, r.velocity_in_global().x());
    return r.position_in_global().x_m() == 0.1;
  }, 5s);
  EXPECT_NEAR(top, 0.05, 1e-9);
}

TEST_F(PlannerService, RecordsAShapePlaysItAndLearnsFromThePose) {
  const std::string file = "/tmp/mf_planner_test_" + std::to_string(test_domain_id()) + ".txt";
  const auto rec = ctl({"record", file, "circle", "r=30mm", "v=100mm/s"});
  ASSERT_EQ(rec.exit_code, 0) << rec.output;
  ASSERT_TRUE(until([](const auto& r) { return r.log_run(); }, 3s));
  ASSERT_TRUE(until([](const auto& r) { return !r.log_run(); }, 10s));
  std::this_thread::sleep_for(300ms);  // the I/O thread writes the file
  const auto t = mf::planner::read_trajectory(file);
  EXPECT_GT(t.size(), 1500u);
  EXPECT_NEAR(t.position.back()[0], 0.0, 1e-9);

  const auto refused = ctl({"learn", file, "--iterations", "2"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("learning needs the measured pose"), std::string::npos) << refused.output;

  start_poses();
  // The reference comes at 50 Hz at rest and the plant is 7 steps late: the first poses take a discovery and some
  // 160 ms, then the planner must have had them for a few steps.
  ASSERT_TRUE(wait_for_poses(5, 5s)) << "the stand-in plant sent the planner no pose";
  const std::string learned = file + ".learned";
  // ctl learn follows each run as the planner reports it (--detach would return at once): two runs of ~2 s each,
  // with the update in between.
  const auto learn = ctl({"learn", file, "--iterations", "2", "--out", learned});
  ASSERT_EQ(learn.exit_code, 0) << learn.output;
  EXPECT_NE(learn.output.find("learning run 1 of 2"), std::string::npos) << learn.output;
  EXPECT_NE(learn.output.find("learning run 2 of 2: last run's mean |error| x"), std::string::npos) << learn.output;
  EXPECT_NE(learn.output.find("learning ended"), std::string::npos) << learn.output;
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < deadline && !std::filesystem::exists(learned)) std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(std::filesystem::exists(learned)) << planner_->output();
  const auto l = mf::planner::read_trajectory(learned);
  double effort = 0;
  for (const auto& f : l.feedforward) effort = std::max(effort, f.cwiseAbs().maxCoeff());
  EXPECT_GT(effort, 0.0);  // the delayed plant left errors to learn from
  EXPECT_NE(planner_->output().find("learning run 2 done"), std::string::npos) << planner_->output();
  std::filesystem::remove(file);
  std::filesystem::remove(learned);
}

}  // namespace
}  // namespace mf::testing
