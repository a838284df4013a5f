#include "common/drive/current_loop.hpp"

#include <algorithm>
#include <cmath>

namespace mf::drive {

void CurrentLoop::set_params(const CurrentLoopParams& p) {
  p_ = p;
  decay_ = std::exp(-p.resistance_ohm * p.period_s / p.inductance_h);
}

void CurrentLoop::reset() {
  integral_ = current_ = voltage_ = 0;
  fuse_blown_ = false;
}

void CurrentLoop::step(double target, bool enabled, double bus_voltage) {
  if (!enabled || fuse_blown_) {
    integral_ = 0;
    voltage_ = 0;
  } else {
    const double error = target - current_;
    const double limit = std::min(p_.voltage_limit_v, std::max(bus_voltage, 0.0));
    const double unclamped = p_.kp_v_per_a * error + p_.ki_v_per_a_s * (integral_ + error * p_.period_s);  // eq. 3.3
    voltage_ = std::clamp(unclamped, -limit, limit);
    // Anti-windup: integrate only while the output is not pushed further into its limit.
    if (voltage_ == unclamped || (unclamped > limit) != (error > 0)) integral_ += error * p_.period_s;
  }
  if (open_ || fuse_blown_) {
    current_ = 0;
    return;
  }
  // eq. 3.1 over the period with the voltage held: i -> V/R + (i - V/R) exp(-R T / L).
  const double steady = voltage_ / p_.resistance_ohm;
  current_ = steady + (current_ - steady) * decay_;
  if (std::abs(current_) > p_.fuse_a) {
    fuse_blown_ = true;
    current_ = 0;
  }
}

}  // namespace mf::drive
