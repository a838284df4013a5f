#include <gtest/gtest.h>

#include <cmath>

#include "common/planner/planner.hpp"

namespace mf::planner {
namespace {

class PlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config.travel_x_m = config.travel_y_m = 0.120;  // prototype with cameras (§6.4)
    planner.configure(config);
    start << 0, 0, 0.006, 0, 0, 0;
    planner.reset(start);
  }
  int run_until_idle(int cap = 100000) {
    int n = 0;
    while (n < cap) {
      planner.update({});
      ++n;
      if (planner.mode() == Mode::kIdle) break;
    }
    return n;
  }
  static std::array<bool, 6> only(Axis a) {
    std::array<bool, 6> m{};
    m[a] = true;
    return m;
  }
  PlannerConfig config;
  Planner planner;
  Vector6 start;
};

TEST_F(PlannerTest, AGoalWithinMaxStepIsAStep) {
  Vector6 g = start;
  g[kX] = 0.0015;  // below the 2 mm max step
  ASSERT_TRUE(planner.goal(g, only(kX)).accepted);
  const auto& out = planner.update({});
  EXPECT_EQ(out.position[kX], 0.0015);
  EXPECT_EQ(planner.mode(), Mode::kIdle);
}

TEST_F(PlannerTest, WhileTheMoverRestsAnIdleReferenceWaitsWhereItIsAndAGoalIsNotDisturbed) {
  PlannerInputs in;
  in.pose_valid = true;
  in.follow_resting_mover = true;
  in.measured << 0.031, -0.017, 0.0021, 0.002, -0.001, 6.5;  // lying on the sheet, tilted, turned once and more
  const auto& out = planner.update(in);
  EXPECT_DOUBLE_EQ(out.position[kX], 0.031);
  EXPECT_DOUBLE_EQ(out.position[kY], -0.017);
  EXPECT_DOUBLE_EQ(out.position[kGamma], 6.5);
  EXPECT_DOUBLE_EQ(out.position[kZ], 0.006);  // lifted to the levitation height, not where it lies
  EXPECT_DOUBLE_EQ(out.position[kAlpha], 0);
  // Levitating again: the reference stays put; a goal ramps from there and the measurement does not move it.
  in.follow_resting_mover = false;
  in.measured[kX] = 0.05;
  EXPECT_DOUBLE_EQ(planner.update(in).position[kX], 0.031);
  Vector6 g = planner.output().position;
  g[kX] = 0.06;
  ASSERT_TRUE(planner.goal(g, only(kX)).accepted);
  planner.update(in);
  EXPECT_NEAR(planner.output().position[kX], 0.031, 1e-5);  // the ramp starts where the reference waited
  in.follow_resting_mover = true;  // even so, a run is not the resting reference
  planner.update(in);
  EXPECT_LT(planner.output().position[kX], 0.04);
}

TEST_F(PlannerTest, ALargerGoalRampsAndArrivesExactly) {
  Vector6 g = start;
  g[kX] = 0.1;
  g[kY] = -0.05;
  ASSERT_TRUE(planner.goal(g, {true, true, false, false, false, false}).accepted);
  const double first = planner.update({}).position[kX];
  EXPECT_GT(first, 0);
  EXPECT_LT(first, 0.0001);  // accelerating, not stepping
  run_until_idle();
  EXPECT_EQ(planner.update({}).position.head<2>(), Eigen::Vector2d(0.1, -0.05));
}

TEST_F(PlannerTest, GoalsPastTheStatorEdgeAreRefusedWithAReasonAndNothingMoves) {
  Vector6 g = start;
  g[kX] = 0.125;
  const Verdict v = planner.goal(g, only(kX));
  EXPECT_FALSE(v.accepted);
  EXPECT_EQ(v.reason, "x 125.0 mm, y 0.0 mm puts the mover's edge past the stator's edge (allowed |x| <= 120.0 mm, |y| <= 120.0 mm)");
  EXPECT_EQ(planner.update({}).position, start);
  g = start;
  g[kZ] = 0.010;
  EXPECT_EQ(planner.goal(g, only(kZ)).reason, "z 10.00 mm is outside the levitation range 4.5 to 7.5 mm");
  g = start;
  g[kX] = std::nan("");
  EXPECT_FALSE(planner.goal(g, only(kX)).accepted);
}

TEST_F(PlannerTest, YawTurnsAnyNumberOfTimes) {
  Vector6 g = start;
  g[kGamma] = 4 * M_PI;
  ASSERT_TRUE(planner.goal(g, only(kGamma)).accepted);
  run_until_idle();
  EXPECT_EQ(planner.update({}).position[kGamma], 4 * M_PI);
}

TEST_F(PlannerTest, ShapesOffTheStatorAreRefusedBeforeAnythingMoves) {
  ShapeRequest r;
  r.kind = ShapeRequest::kCircle;
  r.radius_x_m = r.radius_y_m = 0.12;  // from x = 0 this would reach x = 240 mm
  const Verdict v = planner.shape(r, false);
  EXPECT_FALSE(v.accepted);
  EXPECT_NE(v.reason.find("past the stator's edge"), std::string::npos) << v.reason;
  EXPECT_EQ(planner.mode(), Mode::kIdle);
}

TEST_F(PlannerTest, CircleLogsItsRunAndComesBackToItsStart) {
  Vector6 left = start;
  left[kX] = -0.1;
  planner.goal(left, only(kX));
  run_until_idle();
  ShapeRequest r;
  r.radius_x_m = r.radius_y_m = 0.1;
  r.speed_m_per_s = 0.2;
  r.loops = 2;
  ASSERT_TRUE(planner.shape(r, true).accepted);
  const uint32_t run = planner.update({}).run_id;
  EXPECT_TRUE(planner.update({}).log_run);
  double max_x = -1;
  while (planner.mode() == Mode::kShape) max_x = std::max(max_x, planner.update({}).position[kX]);
  EXPECT_NEAR(max_x, 0.1, 1e-6);  // the far side: x0 + 2 r
  const auto& out = planner.update({});
  EXPECT_FALSE(out.log_run);
  EXPECT_EQ(out.run_id, run);
  EXPECT_NEAR(out.position[kX], -0.1, 1e-9);
  const auto rec = planner.take_recording();
  ASSERT_TRUE(rec.has_value());
  EXPECT_GT(rec->size(), 2000u);
  EXPECT_NEAR(rec->position.back()[kX], -0.1, 1e-9);
}

// A circle centred on a point (cx, cy): the planner ramps to its left point first, then runs it around that centre
// and ends there; the run is logged only from the start of the circle.
TEST_F(PlannerTest, ACentredCircleRampsToItsStartFirstAndRunsAroundTheCentre) {
  ShapeRequest r;
  r.radius_x_m = r.radius_y_m = 0.05;
  r.speed_m_per_s = 0.2;
  r.centred = true;
  r.centre_m = {0.02, -0.03};
  const auto v = planner.shape(r, false);
  ASSERT_TRUE(v.accepted) << v.reason;
  EXPECT_NE(v.reason.find("ramping to its start (x -30.0 mm, y -30.0 mm)"), std::string::npos) << v.reason;
  EXPECT_EQ(planner.mode(), Mode::kApproach);
  EXPECT_FALSE(planner.update({}).log_run) << "approaching is not the run";
  while (planner.mode() == Mode::kApproach) planner.update({});
  ASSERT_EQ(planner.mode(), Mode::kShape);
  EXPECT_NEAR(planner.output().position[kX], -0.03, 1e-9);
  double min_x = 1, max_x = -1, min_y = 1, max_y = -1;
  while (planner.mode() == Mode::kShape) {
    const auto& p = planner.update({}).position;
    EXPECT_TRUE(planner.output().log_run || planner.mode() != Mode::kShape);
    min_x = std::min(min_x, p[kX]), max_x = std::max(max_x, p[kX]);
    min_y = std::min(min_y, p[kY]), max_y = std::max(max_y, p[kY]);
  }
  EXPECT_NEAR((min_x + max_x) / 2, 0.02, 1e-4);
  EXPECT_NEAR((min_y + max_y) / 2, -0.03, 1e-4);
  EXPECT_NEAR(max_x - min_x, 0.1, 1e-4);
  // Off the stator around its centre: refused before anything moves.
  r.centre_m = {0.1, 0};
  EXPECT_FALSE(planner.shape(r, false).accepted);
}

TEST_F(PlannerTest, RectangleVisitsItsCorners) {
  ShapeRequest r;
  r.kind = ShapeRequest::kRectangle;
  r.width_m = 0.08;
  r.height_m = -0.05;
  r.speed_m_per_s = 0.3;
  ASSERT_TRUE(planner.shape(r, false).accepted);
  bool seen_far_corner = false;
  while (planner.mode() == Mode::kShape) {
    const auto& p = planner.update({}).position;
    seen_far_corner |= (p.head<2>() - Eigen::Vector2d(0.08, -0.05)).norm() < 1e-12;
  }
  EXPECT_TRUE(seen_far_corner);
  EXPECT_EQ(planner.update({}).position.head<2>(), Eigen::Vector2d(0, 0));
}

TEST_F(PlannerTest, StopDeceleratesWithoutAJumpInVelocity) {
  Vector6 g = start;
  g[kX] = 0.11;
  planner.goal(g, only(kX));
  for (int i = 0; i < 300; ++i) planner.update({});
  const double v_before = planner.update({}).velocity[kX];
  ASSERT_GT(v_before, 0.2);
  planner.stop();
  double v_prev = v_before, max_dv = 0;
  while (planner.mode() != Mode::kIdle) {
    const double v = planner.update({}).velocity[kX];
    max_dv = std::max(max_dv, std::abs(v - v_prev));
    v_prev = v;
  }
  EXPECT_LE(max_dv, config.xy_acceleration_m_per_s2 * config.step_s * (1 + 1e-9));
  EXPECT_LT(planner.update({}).position[kX], 0.11);
}

TEST_F(PlannerTest, PlaysAFileAfterRampingToItsStartAndLearnsOverRuns) {
  Trajectory t;
  for (int i = 0; i < 500; ++i) {
    Vector6 p = start;
    p[kX] = 0.02 + 0.00002 * i;
    t.position.push_back(p);
    t.feedforward.push_back(Vector6::Constant(0.5));
  }
  PlannerConfig c = config;
  c.ilc.kp[kX] = 1000;
  c.ilc.filter = false;
  planner.configure(c);
  EXPECT_EQ(planner.play(t, 2).reason, "learning needs the measured pose, and none is arriving");
  PlannerInputs seen;
  seen.pose_valid = true;
  seen.measured = start;
  planner.update(seen);
  ASSERT_TRUE(planner.play(t, 2).accepted);
  EXPECT_EQ(planner.mode(), Mode::kApproach);
  int summaries = 0;
  bool fed_forward = false;
  for (int i = 0; i < 20000 && (planner.mode() != Mode::kIdle || i == 0); ++i) {
    PlannerInputs in;
    in.pose_valid = true;
    in.measured = start;  // a plant that never moves: the error is the whole trajectory
    const auto& out = planner.update(in);
    fed_forward |= out.mode == Mode::kPlaying && out.feedforward[kX] == 0.5 && out.log_run;
    if (planner.take_iteration_summary()) ++summaries;
  }
  EXPECT_TRUE(fed_forward);
  EXPECT_EQ(summaries, 2);
  const auto learned = planner.take_learned();
  ASSERT_TRUE(learned.has_value());
  EXPECT_GT(learned->feedforward[100][kX], 0.5);  // pushed towards +x, where the plant lagged
}

}  // namespace
}  // namespace mf::planner

namespace mf::planner {
namespace {

TEST(PlannerLearningOffTheRealTimeThread, HoldsUntilTheUpdateComesBack) {
  PlannerConfig c;
  c.inline_ilc = false;
  c.ilc.kp[kX] = 1000;
  c.ilc.filter = false;
  Planner p;
  p.configure(c);
  Vector6 start;
  start << 0, 0, 0.006, 0, 0, 0;
  p.reset(start);
  Trajectory t;
  for (int i = 0; i < 300; ++i) {
    Vector6 q = start;
    q[kX] = 0.00001 * i;
    t.position.push_back(q);
  }
  t.feedforward.assign(t.size(), Vector6::Zero());
  std::vector<Vector6> buffer(t.size());
  PlannerInputs in;
  in.pose_valid = true;
  in.measured = start;
  p.update(in);
  ASSERT_TRUE(p.play(t, buffer, 2).accepted);
  EXPECT_TRUE(t.position.empty());  // swapped in: the caller got the planner's (empty) storage back
  int holds = 0;
  for (int step = 0; step < 5000 && (p.mode() != Mode::kIdle || step == 0); ++step) {
    p.update(in);
    if (p.learning_update_pending()) {
      ++holds;
      for (int k = 0; k < 20; ++k) EXPECT_EQ(p.update(in).mode, Mode::kLearning);  // holds while we compute
      Trajectory run;
      std::vector<Vector6> measured;
      p.take_learning_run(run, measured);
      ASSERT_EQ(run.size(), 300u);
      const IlcSummary s = ilc_update(run, measured, c.ilc);
      p.resume_learning(run, measured, s);
      ASSERT_TRUE(p.take_iteration_summary().has_value());
    }
  }
  EXPECT_EQ(holds, 2);
  const auto learned = p.take_learned();
  ASSERT_TRUE(learned.has_value());
  EXPECT_EQ(learned->size(), 300u);
}

}  // namespace
}  // namespace mf::planner

namespace mf::planner {
namespace {

// A planner with this ILC dwell at rest at `start`, and the inputs that measure it there.
struct RestingPlanner {
  Planner p;
  Vector6 start = (Vector6() << 0, 0, 0.006, 0, 0, 0).finished();
  PlannerInputs in;
  explicit RestingPlanner(double dwell_s) {
    PlannerConfig c;
    c.ilc.dwell_s = dwell_s;
    p.configure(c);
    p.reset(start);
    in.pose_valid = true;
    in.measured = start;
    p.update(in);
  }
};

TEST(PlannerLearning, AbandonsARunWhenThePoseStopsArriving) {
  RestingPlanner r(0.02);
  auto& p = r.p;
  auto& in = r.in;
  Trajectory t;
  t.position.assign(200, r.start);
  ASSERT_TRUE(p.play(t, 3).accepted);
  for (int i = 0; i < 50; ++i) p.update(in);  // approach (already there), 20 steps' rest, the start of the run
  ASSERT_EQ(p.mode(), Mode::kPlaying);
  for (int i = 0; i < 30; ++i) p.update({});  // the camera lost the mover
  EXPECT_NE(p.mode(), Mode::kPlaying);
  const auto why = p.take_abort();
  ASSERT_TRUE(why.has_value());
  EXPECT_EQ(why->reason(), "learning run 1 abandoned: no measured pose for 21 steps");
}

}  // namespace
}  // namespace mf::planner

namespace mf::planner {
namespace {

TEST(PlannerLearning, ComparesZWithTheHeightCorrectedMeasurement) {
  // One coil 2 mm high under the whole path: a mover measured 2 mm higher than its reference is on target.
  mf::config::Stator st;
  auto* sec = st.add_sections();
  sec->set_id(0);
  sec->set_rows(1);
  sec->set_cols(1);
  auto* c = sec->mutable_measured()->add_coil();
  c->set_z_m(0.002);
  const auto map = mf::stator::CoilMap::from_config(st);
  PlannerConfig cfg;
  cfg.ilc.kp[kZ] = 1000;
  cfg.ilc.filter = false;
  Planner p;
  p.configure(cfg);
  p.set_coil_heights(&map);
  Vector6 start;
  start << 0, 0, 0.006, 0, 0, 0;
  p.reset(start);
  PlannerInputs in;
  in.pose_valid = true;
  in.measured = start;
  in.measured[kZ] = 0.008;  // gap 6 mm over a coil 2 mm high
  p.update(in);
  Trajectory t;
  t.position.assign(100, start);
  ASSERT_TRUE(p.play(t, 1).accepted);
  for (int i = 0; i < 3000 && p.mode() != Mode::kIdle; ++i) p.update(in);
  const auto s = p.take_iteration_summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->mean_abs_error[kZ], 0.0, 1e-12);
}

}  // namespace
}  // namespace mf::planner

namespace mf::planner {
namespace {

// Each learning run starts from rest at the trajectory's start (planner.ilc.dwell_s), as the thesis's did (§7.4):
// a run that ended with the mover still settling does not hand that error to the next.
TEST(PlannerLearning, RestsAtTheStartBeforeEachLearningRun) {
  RestingPlanner r(0.1);
  auto& p = r.p;
  const Vector6& start = r.start;
  Trajectory t;
  t.position.assign(50, start);
  for (size_t i = 0; i < t.size(); ++i) t.position[i][kX] = 1e-5 * static_cast<double>(i);
  t.position.back() = start;  // there and back
  const PlannerInputs& in = r.in;
  ASSERT_TRUE(p.play(t, 2).accepted);
  for (int run = 1; run <= 2; ++run) {
    int resting = 0;
    while (p.mode() == Mode::kApproach && resting < 1000) {
      const auto& out = p.update(in);
      if (p.mode() == Mode::kApproach) {
        EXPECT_EQ(out.position, start);
        EXPECT_EQ(out.velocity, Vector6::Zero());
        ++resting;
      }
    }
    EXPECT_GE(resting, 99) << "run " << run;
    EXPECT_LE(resting, 101) << "run " << run;
    ASSERT_EQ(p.mode(), Mode::kPlaying) << "run " << run;
    EXPECT_EQ(p.iteration(), run);
    for (int i = 0; i < 60 && p.mode() == Mode::kPlaying; ++i) p.update(in);
  }
  EXPECT_EQ(p.mode(), Mode::kIdle);
}

}  // namespace
}  // namespace mf::planner
