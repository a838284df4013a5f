#include "common/control/state_estimator.hpp"

#include <algorithm>

namespace mf::control {

void StateEstimator::configure(const EstimatorSettings& s) {
  s_ = s;
  s_.delay_steps = std::clamp(s.delay_steps, 0, kMaxEstimatorDelay);
  reset();
}

void StateEstimator::reset() {
  for (auto& e : efforts_) e.setZero();
  head_ = 0;
  started_ = false;
  v_delayed_f_.setZero();
  out_.position.setZero();
  out_.velocity.setZero();
}

const EstimatorOutput& StateEstimator::update(const Vector6& x_delayed, const Vector6& v_delayed) {
  const int d = s_.delay_steps;
  const double ts = s_.period_s, g = s_.velocity_filter_gain;
  const Vector6 inv_inertia = s_.inertia.cwiseInverse();
  if (!started_) {
    started_ = true;
    v_delayed_f_ = v_delayed;
  } else {
    // eq. 7.1: v_{n-7,f} = 0.25 v_{n-7} + 0.75 (v_{n-8,f} + F_{n-8}/m Ts)
    v_delayed_f_ = g * v_delayed + (1 - g) * (v_delayed_f_ + effort_ago(d + 1).cwiseProduct(inv_inertia) * ts);
  }
  // eq. 7.2: step the delayed state forward through F_{n-7} .. F_{n-1}.
  Vector6 v = v_delayed_f_, x = x_delayed;
  for (int i = 0; i < d; ++i) {
    x += v * ts;                                                // eq. 7.2b uses v_{n-7+i,f}
    v += effort_ago(d - i).cwiseProduct(inv_inertia) * ts;      // eq. 7.2a
  }
  out_.position = x;
  out_.velocity = v;
  return out_;
}

void StateEstimator::push_pd_effort(const Vector6& f) {
  efforts_[head_] = f;
  head_ = (head_ + 1) % kRing;
}

}  // namespace mf::control
