#pragma once
// Delay compensation (thesis §7.1): the delayed measurement x_{n-7} and its velocity are propagated 7 ms forward
// with the PD efforts of the last cycles, so that P and I act on where the mover is now and D on its present
// velocity. Mass for translations, the moments of inertia for rotations; the integrator's effort is left out.
#include <array>

#include "common/control/types.hpp"

namespace mf::control {

inline constexpr int kMaxEstimatorDelay = 50;

struct EstimatorSettings {
  int delay_steps = 7;               // the loop's latency in controller cycles (§6.2: about 7 ms)
  double period_s = 0.001;           // Ts
  double velocity_filter_gain = 0.25;  // eq. 7.1's weight of the new velocity
  Vector6 inertia = Vector6::Ones();   // m, m, m, Ixx, Iyy, Izz (kg, kg m^2)
};

struct EstimatorOutput {
  Vector6 position;  // x_n, eq. 7.2b
  Vector6 velocity;  // v_{n,f}, eq. 7.2a
};

class StateEstimator {
 public:
  void configure(const EstimatorSettings& s);
  void reset();
  // `measured`: the newest measurement (x_{n-7}); `measured_rate`: its derivative (v_{n-7}, Algorithm 4.1 lines 3-7).
  const EstimatorOutput& update(const Vector6& measured, const Vector6& measured_rate);
  // After the PIDs ran: this cycle's P + D effort (F_n), kept for the next cycles.
  void push_pd_effort(const Vector6& pd_effort);

 private:
  // PD effort i cycles ago (i = 1: the last cycle's).
  const Vector6& effort_ago(int i) const { return efforts_[(head_ - i + kRing) % kRing]; }
  static constexpr int kRing = kMaxEstimatorDelay + 2;
  EstimatorSettings s_;
  std::array<Vector6, kRing> efforts_{};
  int head_ = 0;  // where F_n goes
  bool started_ = false;
  Vector6 v_delayed_f_;  // v_{n-8,f} before the update, v_{n-7,f} after
  EstimatorOutput out_;
};

}  // namespace mf::control
