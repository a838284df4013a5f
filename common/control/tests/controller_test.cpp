#include "common/control/controller.hpp"

#include <gtest/gtest.h>

#include <set>

#include "common/control/from_config.hpp"
#include "common/control/tests/test_support.hpp"

namespace mf::control {
namespace {

class ControllerTest : public ::testing::Test {
 protected:
  void SetUp() override { load("prototype64-camera"); }
  void load(const std::string& name) {
    inst_ = testing::installation(name);
    map_ = mf::stator::CoilMap::from_config(inst_.stator());
    settings_ = controller_settings(inst_);
    c_.configure(settings_, &testing::harmonic_model(), &map_);
    in_.pose_valid = true;
    in_.pose << 0, 0, 0.0043, 0, 0, 0;  // resting on the cover sheet
    in_.reference_valid = true;
    in_.reference << 0, 0, 0.006, 0, 0, 0;
  }
  // One cycle, with the section's report arriving as the amplifier's feedback does (unless `report` is false).
  const ControllerOutputs& step(bool report = true) {
    ++in_.frame;
    if (report) c_.set_section_report(0, section_report_);
    return c_.update(in_);
  }
  SectionReport section_report_ = SectionReport::kActive;
  void levitate() {
    step();
    ASSERT_EQ(c_.enable_drives(), "");
    ASSERT_EQ(c_.enable_control(), "");
    ASSERT_EQ(step().state, ControllerState::kActive);
  }
  mf::config::Installation inst_;
  mf::stator::CoilMap map_;
  ControllerSettings settings_;
  Controller c_;
  ControllerInputs in_;
};

TEST_F(ControllerTest, SettingsAreTheInstallationsTable41Gains) {
  EXPECT_EQ(settings_.gains.kp[kZ], 11000);
  EXPECT_EQ(settings_.gains.ki[kX], 4800);
  EXPECT_EQ(settings_.gains.kd[kGamma], 6.5);
  EXPECT_EQ(settings_.derivative.filter_time_constant_s, 0.002);
  load("magfloor-camera");
  EXPECT_EQ(settings_.gains.ki[kX], 35000);
  EXPECT_EQ(settings_.derivative.filter_time_constant_s, 0.004);
}

TEST_F(ControllerTest, IdleMakesNoTargetsAndRefusesToLevitateWithoutDrives) {
  const auto& o = step();
  EXPECT_EQ(o.state, ControllerState::kIdle);
  for (int k = 0; k < o.section_count; ++k) EXPECT_FALSE(o.sections[k].publish);
  EXPECT_NE(c_.enable_control(), "");
}

TEST_F(ControllerTest, LevitationWrenchLiftsTheMoverAndIsMade) {
  levitate();
  const auto& o = step();
  // z: kp * 1.7 mm + bias (the integrator has barely begun).
  EXPECT_NEAR(o.effort_p[kZ], 11000 * 0.0017, 1e-6);
  EXPECT_NEAR(o.effort_ff[kZ], 62, 1e-12);
  EXPECT_GT(o.wrench_in_mover[kZ], 62 + 18);
  EXPECT_EQ(o.active.count, 36);
  EXPECT_NE(o.allocation.status, AllocationStatus::kSingular);
  EXPECT_LT((o.allocation.achieved - o.wrench_in_mover).norm(), 1e-6 * o.wrench_in_mover.norm());
  EXPECT_GT(o.coil_power_w, 0);
  ASSERT_EQ(o.section_count, 1);
  EXPECT_TRUE(o.sections[0].publish);
  EXPECT_TRUE(o.sections[0].enable);
}

TEST_F(ControllerTest, KiToggleHoldsTheIntegratorsOfAllAxesButZ) {
  levitate();
  in_.pose[kX] = -0.001;  // 1 mm x error
  for (int i = 0; i < 10; ++i) step();
  EXPECT_EQ(c_.output().effort_i[kX], 0.0);   // off while resting (§3.2)
  EXPECT_GT(c_.output().effort_i[kZ], 0.0);   // z integrates
  c_.set_ki_enabled(true);
  step();
  EXPECT_NEAR(c_.output().effort_i[kX], 4800 * 0.001 * 0.001, 1e-9);
}

TEST_F(ControllerTest, FeedForwardIsAddedBeforeAllocation) {
  levitate();
  in_.feedforward[kX] = 5;
  const auto& o = step();
  EXPECT_NEAR(o.effort_ff[kX], 5, 1e-12);
  EXPECT_NEAR(o.wrench_in_global[kX], o.effort_p[kX] + o.effort_i[kX] + o.effort_d[kX] + 5, 1e-9);
}

TEST_F(ControllerTest, CoilHeightRaisesTheReferenceOnTheMagFloor) {
  load("magfloor-camera");
  in_.reference << 0.3, 0.2, 0.006, 0, 0, 0;
  const auto& o = step();
  EXPECT_NEAR(o.reference_used[kZ], 0.006 + map_.height_at(0.3, 0.2), 1e-12);
}

TEST_F(ControllerTest, ShutoffLatchesAtZeroUntilReset) {
  levitate();
  in_.pose[kX] = 0.03;  // 30 mm off
  const auto& o = step();
  EXPECT_EQ(o.state, ControllerState::kShutOff);
  EXPECT_EQ(o.shutoff, Shutoff::kXyError);
  EXPECT_TRUE(o.shutoff_now);
  EXPECT_EQ(o.max_abs_current_a, 0);
  EXPECT_TRUE(o.sections[0].publish);   // released: 0 A, enable low
  EXPECT_FALSE(o.sections[0].enable);
  in_.pose[kX] = 0;
  EXPECT_EQ(step().state, ControllerState::kShutOff);  // latched though the error is gone
  EXPECT_FALSE(step().shutoff_now);
  EXPECT_NE(c_.enable_control(), "");
  for (int i = 0; i < 5; ++i) step();
  EXPECT_FALSE(c_.output().sections[0].publish);  // released a few times, then silent
  EXPECT_EQ(c_.reset(), "");
  EXPECT_EQ(c_.enable_control(), "");
  EXPECT_EQ(step().state, ControllerState::kActive);
}

TEST_F(ControllerTest, StalePoseNaNPoseAndSectionFaultShutOff) {
  levitate();
  for (int i = 0; i < settings_.safety.stale_cycles; ++i) {
    c_.update(in_);  // the same frame again and again
  }
  EXPECT_EQ(c_.output().shutoff, Shutoff::kPoseStale);

  c_.reset();
  c_.enable_control();
  in_.pose[kZ] = std::nan("");
  EXPECT_EQ(step().shutoff, Shutoff::kPoseInvalid);

  c_.reset();
  in_.pose[kZ] = 0.0043;
  c_.enable_control();
  // Just re-engaged, the section may report fail-safe for a few cycles before it resumes.
  section_report_ = SectionReport::kFailsafe;
  for (int i = 0; i <= kSectionEngageGraceCycles; ++i) ASSERT_EQ(step().shutoff, Shutoff::kNone) << "cycle " << i;
  section_report_ = SectionReport::kActive;
  for (int i = 0; i < 5; ++i) ASSERT_EQ(step().shutoff, Shutoff::kNone);
  // Engaged, a fail-safe report shuts off at once, naming the section.
  section_report_ = SectionReport::kFailsafe;
  const auto& o = step();
  EXPECT_EQ(o.shutoff, Shutoff::kSectionFault);
  EXPECT_EQ(o.shutoff_section, 0);
}

TEST_F(ControllerTest, AResetTellsEverySectionEnableLowSoThatAFailSafeOneCanResume) {
  levitate();
  section_report_ = SectionReport::kFailsafe;
  for (int i = 0; i < 40; ++i) step(false);  // cut off: silent, then shut off; its release went unheard
  ASSERT_EQ(c_.output().state, ControllerState::kShutOff);
  for (int i = 0; i < 5; ++i) step(false);
  EXPECT_FALSE(c_.output().sections[0].publish);
  EXPECT_EQ(c_.reset(), "");
  const auto& o = step();
  EXPECT_TRUE(o.sections[0].publish);
  EXPECT_FALSE(o.sections[0].enable);
}

// The reset's few enable-low targets can go unheard by a section whose link just came back (its reader not yet
// matched again): while it reports fail-safe it hears enable low every cycle. Lifted, it has the report timeout
// to say that it resumed; fail-safe after that is a failure at once.
TEST_F(ControllerTest, AFailSafeSectionHearsEnableLowAndHasTheReportTimeoutToResumeAtALift) {
  levitate();
  for (int i = 0; i < 40; ++i) step(false);  // cut off: silent, then shut off
  ASSERT_EQ(c_.output().state, ControllerState::kShutOff);
  EXPECT_EQ(c_.reset(), "");
  for (int i = 0; i < 10; ++i) step(false);  // the reset's release goes unheard
  section_report_ = SectionReport::kFailsafe;  // the link is back: it reports, still fail-safe
  for (int i = 0; i < 20; ++i) {
    const auto& o = step();
    ASSERT_TRUE(o.sections[0].publish) << "cycle " << i;
    EXPECT_FALSE(o.sections[0].enable);
  }
  ASSERT_EQ(c_.enable_control(), "");
  for (int i = 0; i < settings_.safety.section_silent_cycles; ++i)
    ASSERT_EQ(step().shutoff, Shutoff::kNone) << "cycle " << i << ": its report since the lift is on its way";
  section_report_ = SectionReport::kActive;  // resumed
  EXPECT_EQ(step().state, ControllerState::kActive);
  section_report_ = SectionReport::kFailsafe;
  const auto& o = step();
  EXPECT_EQ(o.shutoff, Shutoff::kSectionFault) << "fail-safe after it followed: at once";
  EXPECT_EQ(o.shutoff_section, 0);
}

// A section fail-safe at a lift that never resumes is a failure once the report timeout has passed.
TEST_F(ControllerTest, AFailSafeSectionThatDoesNotResumeAtALiftShutsOffAfterTheReportTimeout) {
  step();
  ASSERT_EQ(c_.enable_drives(), "");
  section_report_ = SectionReport::kFailsafe;
  step();
  ASSERT_EQ(c_.enable_control(), "");
  Shutoff seen = Shutoff::kNone;
  int cycles = 0;
  while (seen == Shutoff::kNone && cycles < 100) seen = step().shutoff, ++cycles;
  EXPECT_EQ(seen, Shutoff::kSectionFault);
  EXPECT_GT(cycles, settings_.safety.section_silent_cycles);
  EXPECT_LE(cycles, settings_.safety.section_silent_cycles + 2);
}

TEST_F(ControllerTest, AnEngagedSectionThatStopsReportingShutsOffNamingIt) {
  levitate();
  for (int i = 0; i < settings_.safety.section_silent_cycles; ++i)
    ASSERT_EQ(step(false).shutoff, Shutoff::kNone) << "cycle " << i;  // a late report is not yet a failure
  const auto& o = step(false);
  EXPECT_EQ(o.shutoff, Shutoff::kSectionSilent) << "silence is not a fault of the section";
  EXPECT_EQ(o.shutoff_section, 0);
  EXPECT_EQ(o.state, ControllerState::kShutOff);
}

// Drives switched off under the mover (ctl drives off, a drive's own enable lost) or a section that went idle or
// into its self-test: the controller must not go on reporting "active" while the mover falls.
TEST_F(ControllerTest, AnEngagedSectionThatStopsDrivingShutsOffSayingSo) {
  for (const auto how : {0, 1, 2}) {
    load("prototype64-camera");
    c_ = Controller();
    c_.configure(settings_, &testing::harmonic_model(), &map_);
    section_report_ = SectionReport::kActive;
    levitate();
    for (int i = 0; i < 2 * kSectionEngageGraceCycles; ++i) ASSERT_EQ(step().shutoff, Shutoff::kNone);
    ++in_.frame;
    if (how == 0) c_.set_section_report(0, SectionReport::kActive, false);
    if (how == 1) c_.set_section_report(0, SectionReport::kIdle, true);
    if (how == 2) c_.set_section_report(0, SectionReport::kSelfTest, true);
    const auto& o = c_.update(in_);
    EXPECT_EQ(o.shutoff, Shutoff::kSectionNotDriving) << "case " << how;
    EXPECT_EQ(o.shutoff_section, 0);
    EXPECT_EQ(shutoff_detail(o.shutoff, 0, o.shutoff_section), "section 0");
  }
}

// At a lift the section's first report since the targets may come late on a loaded host: idle until then is not
// yet a failure, for as long as the report timeout gives it; idle past it is.
TEST_F(ControllerTest, ASectionJustEngagedHasTheReportTimeoutToSayItFollows) {
  section_report_ = SectionReport::kIdle;
  levitate();
  for (int i = 1; i < settings_.safety.section_silent_cycles; ++i)
    ASSERT_EQ(step().shutoff, Shutoff::kNone) << "cycle " << i;
  int cycles = 0;
  while (c_.output().state != ControllerState::kShutOff && cycles < 5) {
    step();
    ++cycles;
  }
  EXPECT_EQ(c_.output().shutoff, Shutoff::kSectionNotDriving);
  EXPECT_LE(cycles, 3);
}

TEST_F(ControllerTest, EnableNamesAFaultedSectionAndTheCommandThatClearsIt) {
  step();
  section_report_ = SectionReport::kFault;
  step();
  ASSERT_EQ(c_.enable_drives(), "");
  EXPECT_EQ(c_.enable_control(), "section 0 still faulted: ctl drives reset first");
  section_report_ = SectionReport::kIdle;
  step();
  EXPECT_EQ(c_.enable_control(), "");
}

TEST_F(ControllerTest, AGainOutOfRangeSaysTheRangeWithItsUnit) {
  EXPECT_EQ(c_.set_gain("kp", kZ, 1), "1 is outside the allowed range [2750, 44000] N/m (0.25x to 4x the installation's 11000)");
  EXPECT_NE(c_.set_gain("kd", kGamma, 1000).find("N m s/rad"), std::string::npos);
  EXPECT_EQ(c_.set_gain("kp", kZ, 12000), "");
}

TEST(ShutoffDetail, SaysTheOffendingQuantityWithItsUnit) {
  EXPECT_EQ(shutoff_detail(Shutoff::kPoseStale, 20, -1), "20 controller cycles without a new frame");
  EXPECT_EQ(shutoff_detail(Shutoff::kXyError, 0.0312, -1), "31.2 mm");
  EXPECT_EQ(shutoff_detail(Shutoff::kYawError, 0.835968, -1), "47.9 deg");
  EXPECT_EQ(shutoff_detail(Shutoff::kCoilsOutOfRange, 14, -1), "14 coils");
  EXPECT_EQ(shutoff_detail(Shutoff::kSectionSilent, 0, 3), "section 3");
  EXPECT_EQ(shutoff_detail(Shutoff::kOperator, 0, -1), "");
}

TEST_F(ControllerTest, TooHighIsCoilsOutOfRange) {
  levitate();
  in_.pose[kZ] = 0.0095;
  EXPECT_EQ(step().shutoff, Shutoff::kCoilsOutOfRange);
}

TEST_F(ControllerTest, ReferenceOffTheStatorOrNaNIsRefusedAndTheLastHeld) {
  levitate();
  in_.reference[kX] = 0.5;  // travel limit 120 mm
  auto o = step();
  EXPECT_TRUE(o.reference_refused);
  EXPECT_EQ(o.reference_used[kX], 0);
  in_.reference[kX] = std::nan("");
  o = step();
  EXPECT_TRUE(o.reference_refused);
  EXPECT_EQ(o.state, ControllerState::kActive);
}

TEST_F(ControllerTest, GainChangesAreValidated) {
  EXPECT_EQ(c_.set_gain("kp", kX, 12000), "");
  EXPECT_NE(c_.set_gain("kp", kX, 1e6), "");          // past 4x the installation's
  EXPECT_NE(c_.set_gain("kd", kZ, std::nan("")), "");
  EXPECT_NE(c_.set_gain("kq", kZ, 1), "");
  EXPECT_NE(c_.set_gain("ki", 7, 1), "");
  levitate();
  in_.pose[kX] = -0.001;
  EXPECT_NEAR(step().effort_p[kX], 12.0, 1e-9);
}

TEST_F(ControllerTest, MoverLeavingASectionReleasesIt) {
  load("magfloor-camera");
  in_.pose << -0.5, 0.0, 0.0038, 0, 0, 0;
  in_.reference << -0.5, 0.0, 0.006, 0, 0, 0;
  levitate();
  auto published = [&] {
    std::set<std::pair<int, bool>> s;
    for (int k = 0; k < c_.output().section_count; ++k)
      if (c_.output().sections[k].publish) s.insert({c_.output().sections[k].section_id, c_.output().sections[k].enable});
    return s;
  };
  const auto before = published();
  ASSERT_FALSE(before.empty());
  for (const auto& [id, enable] : before) EXPECT_TRUE(enable);
  c_.disable_control();
  step();
  for (const auto& [id, enable] : published()) EXPECT_FALSE(enable) << id;
  EXPECT_EQ(published().size(), before.size());
}

}  // namespace
}  // namespace mf::control
