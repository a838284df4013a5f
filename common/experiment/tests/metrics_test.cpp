// The figures of merit on signals whose answers are known in closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "common/experiment/metrics.hpp"

namespace {

using namespace mf::experiment;

Samples make(int n, const std::function<void(double, mf::harness::Sample&)>& f) {
  Samples s(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    s[i].time_s = i * 0.001;
    f(s[i].time_s, s[i]);
  }
  return s;
}

TEST(StepResponse, FirstOrderRiseIsTauLn9AndNoOvershoot) {
  const double tau = 0.02;
  const auto s = make(1000, [&](double t, auto& x) { x.measured[0] = 0.008 * (1 - std::exp(-t / tau)); });
  const auto r = step_response(s, 0, s.size(), measured(0), 0, 0.008);
  EXPECT_NEAR(r.rise_time_s, tau * std::log(9.0), 0.0011);
  EXPECT_DOUBLE_EQ(r.overshoot_pct, 0);
  EXPECT_NEAR(r.settling_time_s, tau * std::log(50.0), 0.0011);  // within 2 %
}

TEST(StepResponse, SecondOrderOvershootMatchesDamping) {
  const double zeta = 0.5, wn = 60, wd = wn * std::sqrt(1 - zeta * zeta);
  const auto s = make(1500, [&](double t, auto& x) {
    x.measured[2] = -0.001 * (1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
  });
  const auto r = step_response(s, 0, s.size(), measured(2), 0, -0.001);  // a step down works the same
  EXPECT_NEAR(r.overshoot_pct, 100 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)), 0.2);
}

TEST(StepResponse, NeverSettledIsNaN) {
  const auto s = make(1000, [&](double t, auto& x) { x.measured[0] = 1 + 0.1 * std::sin(100 * t); });
  EXPECT_TRUE(std::isnan(step_response(s, 0, s.size(), measured(0), 0, 1).settling_time_s));
}

TEST(Latency, ConstantEffortAfterADelayGivesTheDelay) {
  const double kp = 10000, m = 7.0, step = 0.004, delay = 0.0065;
  const double a = kp * step / m;
  const auto s = make(100, [&](double t, auto& x) { x.measured[0] = t > delay ? 0.5 * a * (t - delay) * (t - delay) : 0; });
  EXPECT_NEAR(latency_theory_s(kp, m), 0.00418, 0.00001);  // eq. 6.2
  EXPECT_NEAR(latency_s(s, 0, s.size(), measured(0), 0, step, kp, m), delay, 0.001);
}

TEST(MeanAbs, LagComparesWithTheEarlierReference) {
  const auto s = make(100, [&](double t, auto& x) {
    x.reference[0] = t;
    x.measured[0] = t - 0.007;
  });
  EXPECT_NEAR(mean_abs(s, 0, s.size(), measured(0), reference(0)), 0.007, 1e-12);
  EXPECT_NEAR(mean_abs(s, 0, s.size(), measured(0), reference(0), 7), 0, 1e-12);
}

TEST(RampEnd, OvershootAlongTheMotion) {
  // Moving +x at 0.5 m/s until 0.1 s, then at rest at 0.05 m; the measurement runs 2 mm past and comes back.
  const auto s = make(600, [&](double t, auto& x) {
    x.reference[0] = std::min(t, 0.1) * 0.5;
    x.reference_velocity[0] = t < 0.1 ? 0.5 : 0;
    x.measured[0] = x.reference[0] + (t > 0.1 ? 0.002 * std::exp(-(t - 0.15) * (t - 0.15) / 0.001) : 0);
  });
  EXPECT_NEAR(ramp_end_overshoot(s, 0, s.size()), 0.002, 1e-5);
}

TEST(Statistics, StandardDeviationAndBand) {
  const auto s = make(1000, [&](double t, auto& x) { x.measured[1] = (static_cast<int>(t * 1000) % 2 ? 1 : -1) * 0.003; });
  EXPECT_NEAR(standard_deviation(s, 0, s.size(), measured(1), reference(1)), 0.003, 1e-5);
  const Band b = band(s, 0, s.size(), measured(1));
  EXPECT_DOUBLE_EQ(b.min, -0.003);
  EXPECT_DOUBLE_EQ(b.max, 0.003);
}

}  // namespace
