// A section's safety logic over the simulated drives: targets in, clamps and NaN, the 2 ms fail-safe ramp, the
// re-enable rule, supply trips and faults.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/drive/section_controller.hpp"
#include "common/drive/sim_backend.hpp"
#include "common/drive/supply.hpp"

namespace mf::drive {
namespace {

class Section : public ::testing::Test {
 protected:
  void SetUp() override {
    SimBackendParams bp;
    bp.drives = 4;
    backend = std::make_unique<SimSectionBackend>(bp);
    SectionConfig c;
    c.coil_count = 8;
    ctrl.configure(c);
    fb.resize(4);
    targets.assign(8, 0.f);
  }
  // One 0.5 ms cycle; `send` delivers the targets this cycle.
  const SectionOutputs& cycle(bool send, SectionInputs extra = {}) {
    now_ns += 500'000;
    SectionInputs in = extra;
    in.now_ns = now_ns;
    in.new_targets = send;
    in.target_cycle = send && !repeat ? ++target_cycle : target_cycle;
    in.target_a = targets.data();
    in.target_enable = enable;
    const auto& out = ctrl.update(in, fb.data());
    backend->cycle(out.commands.data(), fb.data());
    bus = supply.update(section_supply_current_a(fb.data(), 4, bus, 1496), 0.0005);
    backend->set_bus_voltage(bus);
    return out;
  }
  void run(int n, bool send) {
    for (int i = 0; i < n; ++i) cycle(send);
  }
  std::unique_ptr<SimSectionBackend> backend;
  SectionController ctrl;
  SupplyModel supply;
  std::vector<DriveFeedback> fb;
  std::vector<float> targets;
  bool enable = true;
  bool repeat = false;  // the writer repeats its last cycle
  uint64_t target_cycle = 0;
  int64_t now_ns = 1'000'000'000;
  double bus = 80;
};

TEST_F(Section, NeverReceivedMeansNotEnabled) {
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  run(20, false);
  EXPECT_EQ(ctrl.update({}, fb.data()).state, SectionState::kIdle);
  for (int d = 0; d < 4; ++d) EXPECT_EQ(backend->coil_current_a(d, 0), 0.0);
}

TEST_F(Section, FollowsTargetsClampsAndRejects) {
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  targets = {1.0f, -2.0f, 12.0f, 0.5f, std::nanf(""), 0, 0, 0};
  const auto& first = cycle(true);
  EXPECT_EQ(first.clamped, 1u);
  EXPECT_EQ(first.rejected, 1u);
  EXPECT_TRUE(first.events.non_finite);
  EXPECT_EQ(first.events.first_bad_coil, 4);
  run(60, true);
  const auto& out = cycle(true);
  EXPECT_EQ(out.state, SectionState::kActive);
  EXPECT_FLOAT_EQ(out.applied_a[2], 9.0f);
  EXPECT_FLOAT_EQ(out.applied_a[4], 0.0f);
  EXPECT_NEAR(backend->coil_current_a(0, 1), -2.0 / backend->calibration(0), 0.01);
  EXPECT_NEAR(backend->coil_current_a(1, 0), 9.0 / backend->calibration(1), 0.02);
  EXPECT_EQ(backend->coil_current_a(2, 0), 0.0);
}

TEST_F(Section, MissedTargetsRampEveryCoilToZeroWithinTwoMilliseconds) {
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  targets = {3, -3, 2, 2, 1, 1, -1, -1};
  run(60, true);
  // Targets stop: after the 5 ms deadline the section goes fail-safe.
  int cycles_to_failsafe = 0;
  SectionEvents ev;
  while (cycles_to_failsafe < 40) {
    ev = cycle(false).events;
    ++cycles_to_failsafe;
    if (ev.failsafe_deadline) break;
  }
  EXPECT_TRUE(ev.failsafe_deadline);
  EXPECT_NEAR(cycles_to_failsafe * 0.5, 5.0, 1.0);  // ms
  int cycles_to_zero = 0;
  while (cycles_to_zero < 40) {
    const auto& out = cycle(false);
    ++cycles_to_zero;
    if (std::all_of(out.applied_a.begin(), out.applied_a.begin() + 8, [](float a) { return a == 0.0f; })) break;
  }
  EXPECT_LE(cycles_to_zero * 0.5, 2.0 + 0.5);  // the ramp reaches 0 A within 2 ms
  // Fresh targets alone do not resume: the controller must re-enable (enable low, then high).
  run(10, true);
  EXPECT_EQ(cycle(true).state, SectionState::kFailsafe);
  enable = false;
  run(2, true);
  enable = true;
  const auto& resumed = cycle(true);
  EXPECT_TRUE(resumed.events.resumed);
  EXPECT_EQ(resumed.state, SectionState::kActive);
}

TEST_F(Section, ASectionItsControllerReleasedGoesIdleWithoutAFailsafe) {
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  targets.assign(8, 2.0f);
  run(40, true);
  enable = false;  // the mover left: 0 A with enable low, then nothing
  targets.assign(8, 0.0f);
  const auto& released = cycle(true);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(released.applied_a[i], 0.0f);
  bool failsafe = false;
  for (int i = 0; i < 30; ++i) failsafe |= cycle(false).events.failsafe_deadline;
  EXPECT_FALSE(failsafe);
  EXPECT_EQ(cycle(false).state, SectionState::kIdle);
  enable = true;  // the mover is back: fresh targets with enable high take the section straight on
  targets.assign(8, 1.0f);
  EXPECT_EQ(cycle(true).state, SectionState::kActive);
}

TEST_F(Section, ARepeatedCycleIsNotFresh) {
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  targets.assign(8, 1.0f);
  run(20, true);
  repeat = true;  // samples keep arriving, all of the same cycle
  bool failsafe = false;
  for (int i = 0; i < 20 && !failsafe; ++i) failsafe = cycle(true).state == SectionState::kFailsafe;
  EXPECT_TRUE(failsafe);
}

TEST_F(Section, LostControllerLivelinessIsAFailsafeAtOnce) {
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  targets.assign(8, 1.0f);
  run(20, true);
  SectionInputs dead;
  dead.controller_alive = false;
  const auto& out = cycle(true, dead);
  EXPECT_EQ(out.state, SectionState::kFailsafe);
  EXPECT_TRUE(out.events.failsafe_liveliness);
}

TEST_F(Section, SupplyOverloadFaultsTheDrivesUntilReset) {
  supply.configure({80, 5, 0.001});  // a 5 A supply against 8 coils at 9 A
  SectionInputs on;
  on.request_drives_on = true;
  cycle(false, on);
  targets.assign(8, 9.0f);
  bool faulted = false;
  for (int i = 0; i < 200 && !faulted; ++i) faulted = cycle(true).state == SectionState::kFault;
  ASSERT_TRUE(faulted);
  EXPECT_TRUE(supply.tripped());
  EXPECT_EQ(fb[0].fault_code, kFaultUndervoltage);
  run(20, true);
  const auto& down = cycle(true);
  EXPECT_EQ(down.state, SectionState::kFault);  // stays down
  for (int i = 0; i < 8; ++i) EXPECT_EQ(down.applied_a[i], 0.0f);
  run(60, true);  // the coils' current dies away through the disabled bridges (L/R = 6.5 ms)
  for (int d = 0; d < 4; ++d) EXPECT_LT(std::abs(backend->coil_current_a(d, 0)), 0.05);
  supply.reset();
  targets.assign(8, 0.5f);
  SectionInputs reset;
  reset.request_fault_reset = true;
  cycle(true, reset);
  run(20, true);
  EXPECT_NE(cycle(true).state, SectionState::kFault);
}

}  // namespace
}  // namespace mf::drive
