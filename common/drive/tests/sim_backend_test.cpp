// The simulated drives on their 2 kHz bus: the state machine, the bus delay and the frequency response of §3.3.2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "common/drive/sim_backend.hpp"

namespace mf::drive {
namespace {

// Drives every drive of `b` into operation enabled through the CiA 402 sequence; returns the cycles it took.
int enable_all(SimSectionBackend& b, std::vector<DriveCommand>& cmd, std::vector<DriveFeedback>& fb) {
  for (int k = 0; k < 40; ++k) {
    bool all = true;
    for (int i = 0; i < b.drive_count(); ++i) {
      const DriveState s = fb[i].state;
      all &= s == DriveState::kOperationEnabled;
      cmd[i].control_word = enable_control_word(s);
    }
    if (all) return k;
    b.cycle(cmd.data(), fb.data());
  }
  return -1;
}

TEST(SimBackend, EnablesThroughTheStateMachineAndAppliesTargetsAfterTheBusDelay) {
  SimBackendParams p;
  p.drives = 2;
  SimSectionBackend b(p);
  std::vector<DriveCommand> cmd(2);
  std::vector<DriveFeedback> fb(2);
  ASSERT_GT(enable_all(b, cmd, fb), 0);
  for (int k = 0; k < 10; ++k) b.cycle(cmd.data(), fb.data());
  cmd[0].target_ticks[0] = 1496;  // 1 A, sent now (cycle 0)
  int seen_at = -1;
  for (int k = 0; k < 10 && seen_at < 0; ++k) {
    b.cycle(cmd.data(), fb.data());
    if (fb[0].actual_ticks[0] > 100) seen_at = k;  // the call returning it
  }
  // Sent with call 0, applied during call 1, sampled at its end, back at call 3: 1.5 ms (§3.3.2).
  EXPECT_EQ(seen_at, 3);
  for (int k = 0; k < 40; ++k) b.cycle(cmd.data(), fb.data());
  // The drive's own scaling: 1496 ticks make 1/calibration A in the coil, and it reports what flows.
  EXPECT_NEAR(b.coil_current_a(0, 0), 1.0 / b.calibration(0), 1e-3);
  EXPECT_NEAR(fb[0].actual_ticks[0] / 1496.0, 1.0 / b.calibration(0), 1e-3);
  EXPECT_EQ(fb[1].actual_ticks[0], 0);
}

TEST(SimBackend, CalibrationFactorsStayWithinTwoPercent) {
  SimBackendParams p;
  p.drives = 64;
  SimSectionBackend b(p);
  double lo = 2, hi = 0;
  for (int i = 0; i < 64; ++i) {
    lo = std::min(lo, b.calibration(i));
    hi = std::max(hi, b.calibration(i));
  }
  EXPECT_GE(lo, 0.98);
  EXPECT_LE(hi, 1.02);
  EXPECT_GT(hi - lo, 0.01);  // they do differ
}

TEST(SimBackend, LowBusVoltageFaultsTheDrivesUntilReset) {
  SimBackendParams p;
  p.drives = 1;
  SimSectionBackend b(p);
  std::vector<DriveCommand> cmd(1);
  std::vector<DriveFeedback> fb(1);
  ASSERT_GT(enable_all(b, cmd, fb), 0);
  b.set_bus_voltage(0);  // the supply cut out
  for (int k = 0; k < 4; ++k) b.cycle(cmd.data(), fb.data());
  EXPECT_EQ(fb[0].state, DriveState::kFault);
  EXPECT_EQ(fb[0].fault_code, kFaultUndervoltage);
  b.set_bus_voltage(80);
  for (int k = 0; k < 4; ++k) b.cycle(cmd.data(), fb.data());
  EXPECT_EQ(fb[0].state, DriveState::kFault);  // latched
  cmd[0].control_word = kControlFaultReset;
  for (int k = 0; k < 4; ++k) b.cycle(cmd.data(), fb.data());
  EXPECT_EQ(fb[0].state, DriveState::kSwitchOnDisabled);
  EXPECT_GT(enable_all(b, cmd, fb), 0);
}

// Amplitude ratio of the feedback to a sine target at f, the master side of the bus (§3.3.2, eq. 3.6): about 500
// samples after the first 5 ms, a sine of the known frequency fitted by least squares.
double gain(double amplitude, double f) {
  SimBackendParams p;
  p.drives = 1;
  SimSectionBackend b(p);
  std::vector<DriveCommand> cmd(1);
  std::vector<DriveFeedback> fb(1);
  enable_all(b, cmd, fb);
  const double ts = p.cycle_s;
  Eigen::MatrixXd a(500, 2);
  Eigen::VectorXd y(500);
  for (int k = 0; k < 510; ++k) {
    cmd[0].target_ticks[0] = static_cast<int32_t>(std::lround(amplitude * std::sin(2 * M_PI * f * k * ts) * 1496 * b.calibration(0)));
    b.cycle(cmd.data(), fb.data());
    if (k >= 10) {
      const double t = k * ts;
      a(k - 10, 0) = std::sin(2 * M_PI * f * t);
      a(k - 10, 1) = std::cos(2 * M_PI * f * t);
      y[k - 10] = fb[0].actual_ticks[0] / 1496.0;
    }
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(y);
  return c.norm() / amplitude;
}

double bandwidth_hz(double amplitude) {
  const double limit = std::pow(10.0, -3.0 / 20);
  double f = 20;
  while (f < 999 && gain(amplitude, f) > limit) f += 10;
  return f;
}

TEST(SimBackend, LargeSignalBandwidthFallsWithAmplitudeAsInFigure38) {
  const double b2 = bandwidth_hz(2), b3 = bandwidth_hz(3), b5 = bandwidth_hz(5);
  RecordProperty("bandwidth_hz_2A_3A_5A", std::to_string(b2) + " " + std::to_string(b3) + " " + std::to_string(b5));
  EXPECT_NEAR(b2, 659, 0.2 * 659);
  EXPECT_NEAR(b3, 432, 0.2 * 432);
  EXPECT_NEAR(b5, 236, 0.2 * 236);
}

}  // namespace
}  // namespace mf::drive
