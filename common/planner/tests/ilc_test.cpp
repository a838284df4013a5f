// ILC (eq. 7.3) on a simulated axis: a 6.6 kg mass under the thesis's PID (Table 4.1, x) that sees its position
// 7 ms late, tracking an x-ramp at 300 mm/s.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "common/planner/ilc.hpp"
#include "common/planner/vector_ramp.hpp"

namespace mf::planner {
namespace {

TEST(FftLowPass, KeepsWhatIsBelowTheCutoffAndRemovesWhatIsAbove) {
  const double ts = 0.001;
  std::vector<double> slow(2000), mixed(2000);
  for (size_t i = 0; i < slow.size(); ++i) {
    const double t = static_cast<double>(i) * ts;
    slow[i] = std::sin(2 * M_PI * 2 * t);
    mixed[i] = slow[i] + 0.5 * std::sin(2 * M_PI * 60 * t);
  }
  const auto f = fft_low_pass(mixed, ts, 10);
  double err = 0;
  for (size_t i = 100; i + 100 < f.size(); ++i) err = std::max(err, std::abs(f[i] - slow[i]));
  EXPECT_LT(err, 0.02);
}

struct Axis {
  std::vector<double> positions;  // what the planner receives at each step: the position 7 steps ago
};

// One run of the trajectory through the plant; returns the measurements the planner would have recorded.
std::vector<Vector6> run_plant(const Trajectory& t) {
  const double m = 6.6, kp = 10000, ki = 4800, kd = 350, ts = t.step_s, tau = 0.002;
  double x = t.position[0][kX], v = 0, integral = 0, d_filtered = 0, last_meas = x;
  std::deque<double> delay(7, x);
  std::vector<Vector6> measured;
  for (size_t i = 0; i < t.size(); ++i) {
    const double meas = delay.front();
    delay.pop_front();
    measured.push_back(Vector6::Zero());
    measured.back()[kX] = meas;
    const double e = t.position[i][kX] - meas;
    const double rdot = i ? (t.position[i][kX] - t.position[i - 1][kX]) / ts : 0;
    d_filtered += ts / tau * ((rdot - (meas - last_meas) / ts) - d_filtered);
    last_meas = meas;
    integral += e * ts;
    const double force = kp * e + ki * integral + kd * d_filtered + t.feedforward[i][kX];
    v += force / m * ts;
    x += v * ts;
    delay.push_back(x);
  }
  return measured;
}

Trajectory x_ramp() {
  Trajectory t;
  VectorRamp<1> r;
  r.set_limits(0.3, 2.5, 0.001);
  r.reset(Eigen::Matrix<double, 1, 1>(-0.06));
  r.set_goal(Eigen::Matrix<double, 1, 1>(0.06));
  for (int i = 0; i < 200; ++i) t.position.push_back(Vector6::Zero());
  while (true) {
    const auto s = r.step();
    Vector6 p = Vector6::Zero();
    p[kX] = s.position[0];
    t.position.push_back(p);
    if (s.arrived) break;
  }
  for (size_t i = 0; i < 200; ++i) t.position[i][kX] = -0.06;
  for (int i = 0; i < 300; ++i) t.position.push_back(t.position.back());
  t.feedforward.assign(t.size(), Vector6::Zero());
  return t;
}

IlcSettings thesis_gains(bool filter) {
  IlcSettings s;
  s.kp[kX] = 2500;  // Table 7.1, 64 coils
  s.kd[kX] = 87.5;
  s.filter = filter;
  s.cutoff_hz = 10;
  s.derivative_filter_s = 0.004;
  return s;
}

TEST(Ilc, ErrorFallsMonotonicallyThenStaysBoundedWithTheFilter) {
  Trajectory t = x_ramp();
  const IlcSettings s = thesis_gains(true);
  std::vector<double> mae;
  for (int it = 0; it < 30; ++it) mae.push_back(ilc_update(t, run_plant(t), s).mean_abs_error[kX]);
  RecordProperty("mae_mm_iterations_1_3_10_30", std::to_string(mae[0] * 1e3) + " " + std::to_string(mae[2] * 1e3) + " " +
                                                     std::to_string(mae[9] * 1e3) + " " + std::to_string(mae[29] * 1e3));
  for (int it = 1; it < 5; ++it) EXPECT_LT(mae[it], mae[it - 1]) << "iteration " << it + 1;
  EXPECT_LT(mae[4], 0.5 * mae[0]);
  for (int it = 5; it < 30; ++it) EXPECT_LT(mae[it], mae[0]) << "iteration " << it + 1;
  EXPECT_TRUE(t.feedforward[t.size() / 2].allFinite());
}

TEST(Ilc, UpdateIsEquation73) {
  Trajectory t;
  for (int i = 0; i < 20; ++i) {
    Vector6 p = Vector6::Zero();
    p[kY] = 0.001 * i;
    t.position.push_back(p);
  }
  t.feedforward.assign(20, Vector6::Constant(1.0));
  std::vector<Vector6> meas(20, Vector6::Zero());  // the plant never moved
  IlcSettings s;
  s.kp[kY] = 100;
  s.filter = false;
  ilc_update(t, meas, s);
  // Step 3: r = 0.003, x_{10} = 0: u = 1 + 100 * 0.003 (kd = 0).
  EXPECT_DOUBLE_EQ(t.feedforward[3][kY], 1.0 + 100 * 0.003);
  EXPECT_DOUBLE_EQ(t.feedforward[3][kX], 1.0);
}

}  // namespace
}  // namespace mf::planner
